/// \file
/// The post-process pass: a full-screen triangle that reads an off-screen target the passes
/// before it drew (the world, usually) and writes the frame: a glow (what is brighter than a
/// threshold, blurred and added back), then a tone map (shaders/post.frag). It reads every texel
/// with texelFetch, so both backends compute the same picture. Off, it copies the source.
#pragma once

#include <memory>

#include "pace/device/backend.hpp"
#include "pace/passes/pass_drawable.hpp"
#include "pace/frame/render_pass.hpp"

namespace pace {

/// A full-screen pass that reads a target, adds glow and tone maps it.
class post_process_pass final : public render_pass {
public:
    /// Exposure and glow of the post-process pass.
    struct settings {
        float exposure = 1.0f;        ///< tone-map curve: > 0; larger lifts the mid-tones more
        float glow_strength = 0.8f;   ///< 0: no glow
        float glow_threshold = 0.7f;  ///< what is brighter than this glows
        float glow_step = 2.0f;       ///< texels between the 5x5 blur's taps (the glow's width / 4)
    };

    /// `source`: the texture it reads (a render target's colour). `b` must outlive the pass.
    static result<std::unique_ptr<post_process_pass>> create(backend& b, texture_handle source, const settings& s,
                                                             std::string name = "post");

    render_target_handle target;  ///< {} = the default target (the frame)

    std::uint32_t prepare(frame_context& ctx) override;
    void encode(frame_context& ctx) override;
    /// Off, the source is copied to the target as it is: the frame shows the world unprocessed.
    void encode_disabled(frame_context& ctx) override;
    std::uint32_t instances_when_disabled() const override { return 1; }

private:
    post_process_pass(std::string name, pass_drawable effect, pass_drawable copy)
        : render_pass(std::move(name)), effect_(std::move(effect)), copy_(std::move(copy)) {}
    void draw(frame_context& ctx, const pass_drawable& with);

    pass_drawable effect_, copy_;
};

}  // namespace pace
