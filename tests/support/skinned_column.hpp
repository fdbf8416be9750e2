// A two-joint column for skinning tests: 0.3 wide and deep, 2 tall, feet at y = 0; joint 0 at
// the origin holds the rings at y = 0 and 1, joint 1 at (0, 1, 0) the ring at y = 2. Its clips
// turn joint 1 about Z, linearly, over 2 seconds (looping):
//   0 "bend_left":  0 -> +90 degrees at t = 1 -> 0  (the tip swings to x = -1)
//   1 "bend_right": 0 -> -90 degrees at t = 1 -> 0  (to x = +1)
//   2 "straight":   0 throughout
//   3 "lean":       joint 0 0 -> +45 degrees at t = 1 -> 0 (the whole column leans left)
// At t = 1 the bent column's tip ring is at x = -1 (or +1), y in [0.85, 1.15].
#pragma once

#include "pace/assets/skeleton.hpp"

namespace pace::test {

animated_model make_column();

}  // namespace pace::test
