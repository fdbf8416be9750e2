// The conformance suite's oracles and files, shared by the GoogleTest suite and pace-conformance.
//   1. backend against backend: every case's image against the first case's;
//   2. golden images: tests/golden/<scene>.png, or <scene>-<backend>.png where backends differ;
//   3. computed values at chosen pixels (the scene's probes).
// Backends drawn in one run agree to the bit (oracle 1: judge_backends); goldens and probes
// compare by the scene's rules (exact for flat scenes, 2/255 and 0.1% for shaded ones, whose
// arithmetic another CPU's code generation may round otherwise). A 1-pixel edge shift applies
// to both only where the scene documents an edge rule.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "backend_cases.hpp"  // tests/support
#include "pace/compare/image_diff.hpp"
#include "scene.hpp"

namespace pace::conformance {

using test::backend_case;

struct rendering {
    backend_case which;
    std::string device;  // short device name for file names, e.g. "llvmpipe"
    image_rgba8 image;
    std::vector<std::string> problems;  // errors and validation messages the backend reported
    std::uint32_t gpu_sets = 0;         // (pass, instance set or list) pairs culled on the GPU
    bool through_renderer = false;      // drawn through a renderer
    std::uint32_t occluded = 0;         // instances occlusion culling hid in the last frame
};

// While it lives, every error and warning logged (a backend's, its validation's) is kept in `into`.
class problem_log {
public:
    explicit problem_log(std::vector<std::string>& into);
    ~problem_log();
    problem_log(const problem_log&) = delete;
    problem_log& operator=(const problem_log&) = delete;
};
// A fresh backend of `which` at width x height with both validations on (the API's layer and
// Pace's validating backend).
result<std::unique_ptr<backend>> make_validated(const backend_case& which, std::uint32_t width, std::uint32_t height);
// The errors and validation warnings `b` counted, as problems (after its work is finished).
void note_counters(backend& b, std::vector<std::string>& problems);

// Draws `scene` on a fresh backend of `which` (validation on), its instance sets and lists
// culled as `culling` says, by occlusion too with `occlusion` (the scenes that draw with it).
result<rendering> render(const conformance_scene& scene, const backend_case& which,
                         culling_mode culling = culling_mode::cpu, bool occlusion = false);

// The rules against goldens: the scene kind's tolerance, and the edge shift where documented.
compare::tolerance rules(const conformance_scene& scene);
// The rules between backends of one run: to the bit, and the edge shift where documented.
compare::tolerance backend_rules(const conformance_scene& scene);

// The probes the image fails, one message each.
std::vector<std::string> check_probes(const conformance_scene& scene, const image_rgba8& image);

struct verdict {
    bool ok = false;
    std::string message;  // what was compared and how it came out
    std::optional<compare::diff_stats> stats;
};

// Oracle 2: `actual` against its golden `expected` under the scene's rules.
verdict judge(const conformance_scene& scene, const image_rgba8& actual, const image_rgba8& expected);
// Oracle 1: one backend's image against another's, drawn in the same run, under backend_rules.
verdict judge_backends(const conformance_scene& scene, const image_rgba8& actual, const image_rgba8& expected);

struct goldens {
    std::filesystem::path dir;
    // The golden for a backend: <scene>-<backend>.png if it exists, else <scene>.png.
    std::filesystem::path path_for(const conformance_scene& scene, const std::string& backend) const;
    result<image_rgba8> load(const conformance_scene& scene, const std::string& backend) const;
    // Writes the goldens for one scene from its renderings: one file when every image is equal to
    // the bit, one per backend otherwise (removing the other form). Returns one line per file
    // saying whether it is new, changed (and by how much) or unchanged.
    result<std::vector<std::string>> update(const conformance_scene& scene, const std::vector<rendering>& images) const;
};

std::filesystem::path default_golden_dir();
std::filesystem::path default_output_dir();

// Writes <scene>-<backend>-<device>.actual.png, .expected.png, .diff.png and .mask.png into
// `dir` and returns their paths, for a failure's log.
std::vector<std::filesystem::path> write_failure_images(const std::filesystem::path& dir, const conformance_scene& scene,
                                                        const rendering& actual, const image_rgba8& expected);

}  // namespace pace::conformance
