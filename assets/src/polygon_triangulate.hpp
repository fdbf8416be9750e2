// One OBJ polygon into triangles: a quad by its shorter diagonal (as tinyobjloader does), a
// convex polygon as a fan (O(n)), and a concave one by ear clipping, whose steps (corner tests)
// are counted against what the file has left, so a file of many large concave polygons is
// refused in bounded time instead of costing the cube of their size.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <glm/vec3.hpp>

namespace pace {

inline constexpr std::uint64_t max_triangulation_steps = 1ull << 29;  // a file's ear-clipping steps: about 2 s

// Appends triangles as corner numbers (0 to n-1) to `out`; false, with nothing appended, when
// ear clipping would take more than `steps_left` steps (which it decrements by those it took).
bool triangulate_polygon(std::span<const glm::vec3> corners, std::vector<std::uint32_t>& out, std::uint64_t& steps_left);

}  // namespace pace
