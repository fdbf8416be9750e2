#include "pace/assets/animation_bake.hpp"

#include <cmath>
#include <cstring>
#include <span>

#include "pace/base/budget.hpp"

namespace pace {

result<animation_palette> bake_palette(const skeleton& s, const std::vector<animation_clip>& clips,
                                       const bake_options& options) {
    if (!(options.rate > 0.0f && options.rate <= 1000.0f))
        return make_error(log_code::invalid_argument, "bake: a rate of " + std::to_string(options.rate) +
                                                          " frames per second (more than 0, at most 1000)");
    if (s.joint_count() == 0) return make_error(log_code::invalid_argument, "bake: the skeleton has no joints");
    if (clips.size() > PACE_MAX_CLIPS)
        return make_error(log_code::out_of_range, "bake: " + std::to_string(clips.size()) + " clips (at most " +
                                                      std::to_string(PACE_MAX_CLIPS) + ")");
    animation_palette p;
    p.joints = s.joint_count();
    p.morph_targets = std::uint32_t(s.morph_rest.size());
    const std::uint64_t width = std::max<std::uint64_t>(3ull * p.joints + (p.morph_targets + 3) / 4, std::max<std::size_t>(clips.size(), 1));
    if (width > max_palette_side)
        return make_error(log_code::out_of_range, "bake: " + std::to_string(p.joints) + " joints need a palette " +
                                                      std::to_string(width) + " texels wide (at most " +
                                                      std::to_string(max_palette_side) + ")");
    p.width = std::uint32_t(width);
    std::uint64_t rows = 1;
    const animation_clip rest{"rest", 0.0f, {}};
    const std::span<const animation_clip> all = clips.empty() ? std::span(&rest, 1) : std::span(clips);
    for (const animation_clip& c : all) {
        baked_clip b{c.name, std::uint32_t(rows), 1, 0.0f, options.loop, c.duration};
        if (c.duration > 0.0f) {
            const double n = std::max(1.0, std::round(double(c.duration) * options.rate));
            b.frames = std::uint32_t(std::min(n, double(max_palette_side))) + (options.loop ? 0 : 1);
            b.frames_per_second = float(n / c.duration);
        }
        rows += b.frames;
        if (rows > max_palette_side)
            return make_error(log_code::out_of_range, "bake: the clips need " + std::to_string(rows) +
                                                          " palette rows at " + std::to_string(options.rate) +
                                                          " frames per second (at most " + std::to_string(max_palette_side) +
                                                          "); bake at a lower rate");
        p.clips.push_back(b);
    }
    p.height = std::uint32_t(rows);
    // What the palette costs before it is sampled: its texels against the memory budget, and its
    // work (every channel evaluated at every row) against a bound, so a small file of many
    // channels on a long clip is refused at once rather than baked for minutes.
    // The texels are held twice while the palette is drawn with: here, and in the copy its upload
    // makes (a staging buffer on Vulkan, the driver's own on GL).
    memory_account budget("bake");
    if (status st = budget.charge(saturating_mul(saturating_mul(saturating_mul(p.width, p.height), sizeof(glm::vec4)), 2),
                                  "a palette of " + std::to_string(p.width) + "x" + std::to_string(p.height) +
                                      " RGBA32F texels, and its upload's copy,");
        !st)
        return st.err();
    std::uint64_t samples = 0;
    for (std::size_t c = 0; c < p.clips.size(); ++c)
        samples = saturating_add(samples, saturating_mul(p.clips[c].frames, clips.empty() ? 0 : all[c].channels.size()));
    if (samples > max_bake_samples)
        return make_error(log_code::input_too_large, "bake: the clips' channels sampled at every palette row are " + std::to_string(samples) +
                                                         " samples (at most " + std::to_string(max_bake_samples) + "); bake at a lower rate");
    p.texels.assign(std::size_t(p.width) * p.height, glm::vec4(0.0f));
    for (std::size_t c = 0; c < p.clips.size(); ++c) {
        const baked_clip& b = p.clips[c];
        p.texels[c] = {float(b.first_row), float(b.frames), b.frames_per_second, b.loop ? 1.0f : 0.0f};
        for (std::uint32_t f = 0; f < b.frames; ++f) {
            const float time = b.frames_per_second > 0 ? float(f) / b.frames_per_second : 0.0f;
            const std::vector<glm::mat4> m = joint_matrices(s, clips.empty() ? nullptr : &all[c], time);
            glm::vec4* row = p.texels.data() + std::size_t(b.first_row + f) * p.width;
            for (std::uint32_t j = 0; j < p.joints; ++j)
                for (int r = 0; r < 3; ++r) row[3 * j + r] = {m[j][0][r], m[j][1][r], m[j][2][r], m[j][3][r]};
            if (p.morph_targets == 0) continue;
            const std::vector<float> w = morph_weights(s, clips.empty() ? nullptr : &all[c], time);
            for (std::uint32_t t = 0; t < p.morph_targets; ++t) row[3 * p.joints + t / 4][int(t % 4)] = w[t];
        }
    }
    return p;
}

std::vector<float> animation_palette::morphs(std::uint32_t clip, std::uint32_t f) const {
    const glm::vec4* row = texels.data() + std::size_t(clips[clip].first_row + f) * width;
    std::vector<float> out(morph_targets);
    for (std::uint32_t t = 0; t < morph_targets; ++t) out[t] = row[3 * joints + t / 4][int(t % 4)];
    return out;
}

result<morph_deltas> bake_morph_deltas(const mesh_data& mesh, std::uint32_t joints) {
    morph_deltas d;
    d.targets = std::uint32_t(mesh.morph_targets.size());
    const std::uint64_t texels = 1 + 2ull * mesh.positions.size() * d.targets;
    d.width = std::uint32_t(std::min<std::uint64_t>(texels, 4096));
    const std::uint64_t height = (texels + d.width - 1) / d.width;
    if (height > max_palette_side)
        return make_error(log_code::out_of_range, "bake: " + std::to_string(d.targets) + " morph targets of " +
                                                      std::to_string(mesh.positions.size()) + " vertices need " + std::to_string(texels) +
                                                      " texels (at most " + std::to_string(4096ull * max_palette_side) + ")");
    d.height = std::uint32_t(height);
    memory_account budget("bake");
    if (status st = budget.charge(saturating_mul(saturating_mul(std::uint64_t(d.width) * d.height, sizeof(glm::vec4)), 2),
                                  "morph deltas of " + std::to_string(d.width) + "x" + std::to_string(d.height) + " RGBA32F texels, and their upload's copy,");
        !st)
        return st.err();
    d.texels.assign(std::size_t(d.width) * d.height, glm::vec4(0.0f));
    d.texels[0] = {float(d.targets), float(3 * joints), 0.0f, 0.0f};
    for (std::uint32_t t = 0; t < d.targets; ++t) {
        const mesh_data::morph_target& m = mesh.morph_targets[t];
        for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
            const std::size_t at = 1 + 2 * (v * d.targets + t);
            if (v < m.positions.size()) d.texels[at] = glm::vec4(m.positions[v], 0.0f);
            if (v < m.normals.size()) d.texels[at + 1] = glm::vec4(m.normals[v], 0.0f);
        }
    }
    return d;
}

void add_pose_points(mesh_data& mesh, const animation_palette& palette, std::optional<std::uint32_t> clip) {
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (std::uint32_t c = 0; c < palette.clips.size(); ++c) {
        if (clip && c != *clip) continue;
        for (std::uint32_t f = 0; f < palette.clips[c].frames; ++f)
            for (const glm::vec3& p : skin_positions(mesh, palette.frame(c, f), palette.morphs(c, f))) lo = glm::min(lo, p), hi = glm::max(hi, p);
    }
    if (lo.x > hi.x) return;  // no frame
    for (int k = 0; k < 8; ++k) mesh.pose_points.push_back({k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z});
}

texture_desc morph_deltas::texture(std::string name) const {
    return {.name = std::move(name), .width = width, .height = height, .format = texture_format::rgba32f,
            .pixels = std::as_bytes(std::span(texels))};
}

texture_desc animation_palette::texture(std::string name) const {
    return {.name = std::move(name), .width = width, .height = height, .format = texture_format::rgba32f,
            .pixels = std::as_bytes(std::span(texels))};
}

std::vector<glm::mat4> animation_palette::frame(std::uint32_t clip, std::uint32_t f) const {
    const glm::vec4* row = texels.data() + std::size_t(clips[clip].first_row + f) * width;
    std::vector<glm::mat4> out(joints, glm::mat4(1.0f));
    for (std::uint32_t j = 0; j < joints; ++j)
        for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) out[j][c][r] = row[3 * j + r][c];
    return out;
}

std::vector<glm::mat4> animation_palette::at(std::uint32_t clip, float time) const {
    // As pace_skin_matrix in shaders/pace.glsl does it.
    const baked_clip& b = clips[clip];
    float f = time * b.frames_per_second;
    const float last = float(b.frames - 1);
    f = b.loop ? f - float(b.frames) * std::floor(f / float(b.frames)) : std::clamp(f, 0.0f, last);
    const float f0 = std::min(std::floor(f), last);
    const auto i0 = std::uint32_t(f0);
    const std::uint32_t i1 = b.loop ? (i0 + 1) % b.frames : std::min(i0 + 1, b.frames - 1);
    const float w = f - f0;
    std::vector<glm::mat4> a = frame(clip, i0), c = frame(clip, i1);
    for (std::uint32_t j = 0; j < joints; ++j) a[j] = a[j] * (1.0f - w) + c[j] * w;
    return a;
}

}  // namespace pace
