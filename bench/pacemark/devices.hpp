// pacemark --devices N --split sort-last|sort-first: the Pacemark grid drawn by N devices in one
// process (multi_device.hpp), each a backend on a render thread of its own, composited into the
// frame; measured side by side with one device in the same run (blocks of frames, alternating),
// with the last frames compared. Reports each device's time to its pixels, the composite and
// the bytes each frame reads back.
#pragma once

#include "options.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace::pacemark {

int run_devices(const options& o);

// The scene a share of the frame is drawn of (--devices, --distributed): the pacemark grid or
// the crowd scene, as the options give it.
scene_config shared_scene(const options& o);

}  // namespace pace::pacemark
