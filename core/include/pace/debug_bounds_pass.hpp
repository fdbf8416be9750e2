// The debug pass: the bounding sphere of every instance the followed camera sees, drawn as a
// wire cube around the sphere over the scene (lines, depth-tested against what the world drew,
// not written), so culling can be checked by eye. Off in the showcase until asked for.
#pragma once

#include <memory>
#include <vector>

#include "pace/backend.hpp"
#include "pace/camera.hpp"
#include "pace/render_pass.hpp"

namespace pace {

class debug_bounds_pass final : public render_pass {
public:
    // Creates the wire cube and its pipeline on `b`, which must outlive the pass.
    static result<std::unique_ptr<debug_bounds_pass>> create(backend& b, const camera& follows,
                                                             glm::vec4 color = {1.0f, 0.9f, 0.1f, 1.0f},
                                                             std::string name = "debug_bounds");
    ~debug_bounds_pass() override;

    render_target_handle target;  // {} = the default target: draw over the world's pass

    std::uint32_t prepare(frame_context& ctx) override;
    void encode(frame_context& ctx) override;
    queue_stats stats() const override { return {.visible_transforms = 0, .jobs = 0, .batches = boxes_.empty() ? 0u : 1u}; }
    std::uint32_t boxes() const { return std::uint32_t(boxes_.size()); }

private:
    debug_bounds_pass(backend& b, const camera& follows, std::string name)
        : render_pass(std::move(name)), backend_(b), follows_(follows) {}

    backend& backend_;
    const camera& follows_;
    pipeline_handle pipeline_;
    buffer_handle vertices_, indices_;
    parameter_block_handle color_;
    std::vector<glm::mat4> boxes_;  // this frame's: the unit cube moved and scaled onto each sphere
};

}  // namespace pace
