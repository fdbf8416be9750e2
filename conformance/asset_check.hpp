// Conformance on the user's own file (pace-conformance FILE): the model drawn as it means
// (asset_view.hpp) on every headless backend at the same pose times, each backend's frames
// compared with the first's to the bit, and an HTML report of it: the frames side by side, a
// heat map where they differ, and the verdict.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "backend_cases.hpp"  // tests/support
#include "pace/compare/image_diff.hpp"

namespace pace::conformance {

struct asset_check_options {
    std::uint32_t width = 640, height = 480;
    std::uint32_t frames = 0;  // pose times spread over the clip (one: its start); 0: 4 for a model with a clip, else 1
    std::string clip;          // the clip played (empty: the first)
};

struct asset_case {
    test::backend_case which;
    std::string device;                 // the device's own name
    std::vector<image_rgba8> frames;    // one per pose time; empty when it could not draw
    std::vector<std::optional<compare::diff_stats>> vs_reference;  // per frame (none for the reference)
    std::vector<std::string> problems;  // its errors and validation messages
};

struct asset_report {
    std::string file, summary;
    asset_check_options options;
    std::vector<float> times;  // seconds into the clip, per frame
    std::vector<asset_case> cases;
    double coverage = 0.0;  // of the reference's first frame: pixels not the clear colour
    std::vector<std::string> failures;  // why the verdict is not a pass; empty: it is

    bool passed() const { return failures.empty(); }
};

// Draws `file` on each of `cases` (the first is the reference) with validation on. Fails only
// where the file cannot be read; a backend that cannot draw it is a failure in the report.
result<asset_report> check_asset(const std::filesystem::path& file, const std::vector<test::backend_case>& cases,
                                 const asset_check_options& options);

// The report as `html` with its pictures beside it (`html`'s stem + "_files/"), self-contained
// in that folder: frames side by side per pose time, a heat map per differing backend, the verdict.
status write_asset_report(const asset_report& report, const std::filesystem::path& html);

}  // namespace pace::conformance
