// A conformance scene is data: a name, what it tests, how exact the backends must agree, the
// pixels whose values are known, and a function that draws it on any backend. The suite, its
// command-line runner and docs/testing.md's table iterate over `all_scenes()`.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "pace/base/image.hpp"
#include "scene_kit.hpp"  // tests/support

namespace pace::conformance {

using test::quad_vertex;
using test::scene_kit;
using test::to_rgba8;

// Backends agree to the bit on every scene (the programs fix the order of their arithmetic,
// pace.glsl). Against the goldens, which another machine's code generation may round
// otherwise: flat, every pixel is a constant colour or a clear colour, so exact; shaded,
// filtering, blending, lighting or encoding arithmetic, at most 2/255 per channel and 0.1% of
// pixels may differ.
enum class scene_kind { flat, shaded };

// A computed value: the pixel (memory order: row 0 is the bottom) must hold `expected` within
// `tolerance` per channel, on every backend.
struct probe {
    std::uint32_t x = 0, y = 0;
    rgba8 expected;
    int tolerance = 0;
    std::string what;
};

struct conformance_scene {
    std::string name;
    std::string what;
    scene_kind kind = scene_kind::flat;
    std::uint32_t width = 64, height = 64;
    // Non-empty where rasterization rules legitimately differ on shared edges: why a 1-pixel
    // positional tolerance applies to this scene.
    std::string edge_rule;
    std::vector<probe> probes;
    // It draws instance sets: culled on the GPU (renderer::set_culling), some must be.
    bool instance_sets = false;
    // It draws with occlusion culling too (renderer::set_occlusion): the same image, to the bit,
    // and some instances hidden.
    bool occlusion = false;
    std::function<result<image_rgba8>(scene_kit&)> draw;
};

const std::vector<conformance_scene>& all_scenes();
const conformance_scene* find_scene(std::string_view name);

// The scene tables, one per file.
void add_raster_scenes(std::vector<conformance_scene>& out);    // streams recorded by hand
void add_renderer_scenes(std::vector<conformance_scene>& out);  // through the renderer
void add_pass_scenes(std::vector<conformance_scene>& out);      // the multi-pass renderer's passes and materials
void add_crowd_scenes(std::vector<conformance_scene>& out);     // instance sets: tints, LOD levels, impostors
void add_skinned_scenes(std::vector<conformance_scene>& out);   // skinned instances: poses, clips, shadows
void add_gpu_scenes(std::vector<conformance_scene>& out);       // indirect draws, multisampling, target formats, updates
void add_pbr_scenes(std::vector<conformance_scene>& out);       // the metallic-roughness programs: BRDF, maps, alpha, sides

}  // namespace pace::conformance
