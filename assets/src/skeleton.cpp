#include "pace/assets/skeleton.hpp"

#include <algorithm>
#include <cmath>

namespace pace {

glm::mat4 node_transform::local() const {
    if (matrix) return *matrix;
    return glm::translate(glm::mat4(1.0f), translation) * glm::mat4_cast(rotation) * glm::scale(glm::mat4(1.0f), scale);
}

std::vector<std::int32_t> skeleton::joint_of_nodes() const {
    std::vector<std::int32_t> out(nodes.size(), -1);
    for (std::uint32_t j = 0; j < joint_nodes.size(); ++j) out[joint_nodes[j]] = std::int32_t(j);
    return out;
}

std::optional<std::uint32_t> animated_model::find_clip(std::string_view name) const {
    for (std::uint32_t c = 0; c < clips.size(); ++c)
        if (clips[c].name == name) return c;
    return std::nullopt;
}

namespace {

// Hermite spline between keys (glTF's cubic spline): p0, its out-tangent m0, p1, its in-tangent
// m1, over an interval of dt seconds.
glm::vec4 hermite(glm::vec4 p0, glm::vec4 m0, glm::vec4 p1, glm::vec4 m1, float dt, float t) {
    const float t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * dt * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * dt * m1;
}

glm::quat as_quat(glm::vec4 v) { return glm::quat(v.w, v.x, v.y, v.z); }

// The channel's value at `time`: held before the first key and after the last.
glm::vec4 sample(const animation_channel& c, float time) {
    const bool cubic = c.interpolation == interpolation::cubic_spline;
    auto value = [&](std::size_t k) { return cubic ? c.values[3 * k + 1] : c.values[k]; };
    const std::size_t n = c.times.size();
    if (time <= c.times.front()) return value(0);
    if (time >= c.times.back()) return value(n - 1);
    const std::size_t k1 = std::size_t(std::upper_bound(c.times.begin(), c.times.end(), time) - c.times.begin());
    const std::size_t k0 = k1 - 1;
    const float dt = c.times[k1] - c.times[k0];
    const float t = dt > 0 ? (time - c.times[k0]) / dt : 0.0f;
    switch (c.interpolation) {
        case interpolation::step: return value(k0);
        case interpolation::cubic_spline: {
            glm::vec4 v = hermite(c.values[3 * k0 + 1], c.values[3 * k0 + 2], c.values[3 * k1 + 1], c.values[3 * k1], dt, t);
            if (c.path == channel_path::rotation) {
                const glm::quat q = glm::normalize(as_quat(v));
                v = {q.x, q.y, q.z, q.w};
            }
            return v;
        }
        case interpolation::linear:
            if (c.path == channel_path::rotation) {
                const glm::quat q = glm::slerp(as_quat(c.values[k0]), as_quat(c.values[k1]), t);
                return {q.x, q.y, q.z, q.w};
            }
            return glm::mix(c.values[k0], c.values[k1], t);
    }
    return value(k0);
}

}  // namespace

std::vector<glm::mat4> joint_matrices(const skeleton& s, const animation_clip* clip, float time) {
    std::vector<node_transform> local(s.nodes.size());
    for (std::size_t n = 0; n < s.nodes.size(); ++n) local[n] = s.nodes[n].rest;
    if (clip) {
        time = std::clamp(time, 0.0f, clip->duration);
        for (const animation_channel& c : clip->channels) {
            if (c.node >= local.size() || c.times.empty()) continue;
            const glm::vec4 v = sample(c, time);
            node_transform& t = local[c.node];
            switch (c.path) {
                case channel_path::translation: t.translation = glm::vec3(v); break;
                case channel_path::rotation: t.rotation = glm::normalize(as_quat(v)); break;
                case channel_path::scale: t.scale = glm::vec3(v); break;
                case channel_path::weights: break;  // morph_weights
            }
        }
    }
    std::vector<glm::mat4> global(s.nodes.size());
    for (std::size_t n = 0; n < s.nodes.size(); ++n) {
        const glm::mat4 l = local[n].local();
        global[n] = s.nodes[n].parent < 0 ? l : global[std::size_t(s.nodes[n].parent)] * l;
    }
    std::vector<glm::mat4> out(s.joint_nodes.size());
    for (std::size_t j = 0; j < out.size(); ++j) out[j] = s.fit * global[s.joint_nodes[j]] * s.inverse_bind[j];
    return out;
}

std::vector<float> morph_weights(const skeleton& s, const animation_clip* clip, float time) {
    std::vector<float> out(s.morph_rest.size(), 0.0f);
    if (!clip) return out;
    time = std::clamp(time, 0.0f, clip->duration);
    for (const animation_channel& c : clip->channels) {
        if (c.path != channel_path::weights || c.times.empty()) continue;
        const glm::vec4 v = sample(c, time);
        for (std::uint32_t k = 0; k < 4; ++k)
            if (c.first_target + k < out.size()) out[c.first_target + k] = v[int(k)] - s.morph_rest[c.first_target + k];
    }
    return out;
}

std::vector<glm::vec3> skin_positions(const mesh_data& mesh, std::span<const glm::mat4> joints, std::span<const float> morphs) {
    std::vector<glm::vec3> out(mesh.positions.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        glm::mat4 m(0.0f);
        for (int k = 0; k < 4; ++k)
            if (mesh.weights[i][k] != 0.0f) m += mesh.weights[i][k] * joints[mesh.joints[i][k]];
        glm::vec3 p = mesh.positions[i];
        for (std::size_t t = 0; t < morphs.size() && t < mesh.morph_targets.size(); ++t)
            if (morphs[t] != 0.0f) p += morphs[t] * mesh.morph_targets[t].positions[i];
        out[i] = glm::vec3(m * glm::vec4(p, 1.0f));
    }
    return out;
}

void fit_height(animated_model& model, float height) {
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    for (const glm::vec3& p : model.mesh.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    if (model.mesh.positions.empty()) return;
    const float s = height / std::max(hi.y - lo.y, 1e-6f);
    const glm::mat4 f = glm::scale(glm::mat4(1.0f), glm::vec3(s)) *
                        glm::translate(glm::mat4(1.0f), -glm::vec3(0.5f * (lo.x + hi.x), lo.y, 0.5f * (lo.z + hi.z)));
    for (glm::vec3& p : model.mesh.positions) p = glm::vec3(f * glm::vec4(p, 1.0f));
    // Bind-space points moved by f: a joint matrix M becomes f * M * f^-1, so that posing the
    // fitted vertices gives the fitted pose.
    const glm::mat4 inv = glm::inverse(f);
    model.skeleton.fit = f * model.skeleton.fit;
    for (glm::mat4& ib : model.skeleton.inverse_bind) ib = ib * inv;
}

}  // namespace pace
