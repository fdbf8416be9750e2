// pacemark --devices N --split sort-last|sort-first: the Pacemark grid drawn by N devices in one
// process (multi_device.hpp), each a backend on a render thread of its own, composited into the
// frame; measured side by side with one device in the same run (blocks of frames, alternating),
// with the last frames compared. Reports each device's time to its pixels, the composite and
// the bytes each frame reads back.
#pragma once

#include "options.hpp"
#include <nlohmann/json.hpp>
#include <vector>

#include "pace/base/image.hpp"
#include "pace/scenes/pacemark_scene.hpp"

namespace pace::pacemark {

int run_devices(const options& o);

// The scene a share of the frame is drawn of (--devices, --distributed): the pacemark grid or
// the crowd scene, as the options give it.
scene_config shared_scene(const options& o);

// What both write at the end: the report (--report) and the composited frame (--out); false,
// with the message on stderr, when either cannot be written.
bool write_outputs(const options& o, const nlohmann::json& report, const image_rgba8& frame);
double median_of(std::vector<double> v);

}  // namespace pace::pacemark
