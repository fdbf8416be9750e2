#include "pace/scenes/figure.hpp"

#include <cmath>
#include <numbers>

namespace pace::pacemark {

namespace {

// Appends the triangles of a closed surface of revolution about a vertical axis through
// `centre`: rings from the bottom pole to the top, radius(t) and height(t) for t in [0, 1].
template <class Radius, class Height>
void add_revolved(mesh_data& m, std::uint32_t submesh, glm::vec3 centre, glm::vec2 scale_xz, std::uint32_t segments,
                  std::uint32_t rings, Radius radius, Height height) {
    const auto base = static_cast<std::uint32_t>(m.positions.size());
    std::vector<glm::vec3> ring_points;
    for (std::uint32_t r = 0; r <= rings; ++r) {
        const float t = float(r) / float(rings);
        for (std::uint32_t s = 0; s < segments; ++s) {
            const float a = 2.0f * std::numbers::pi_v<float> * float(s) / float(segments);
            const float rad = radius(t);
            m.positions.push_back(centre + glm::vec3(std::sin(a) * rad * scale_xz.x, height(t), std::cos(a) * rad * scale_xz.y));
        }
    }
    // Normals from the surface's neighbours (central differences along both directions).
    for (std::uint32_t r = 0; r <= rings; ++r)
        for (std::uint32_t s = 0; s < segments; ++s) {
            const glm::vec3& up = m.positions[base + std::min(r + 1, rings) * segments + s];
            const glm::vec3& down = m.positions[base + (r > 0 ? r - 1 : 0) * segments + s];
            const glm::vec3& left = m.positions[base + r * segments + (s + segments - 1) % segments];
            const glm::vec3& right = m.positions[base + r * segments + (s + 1) % segments];
            glm::vec3 n = glm::cross(right - left, up - down);
            const glm::vec3 p = m.positions[base + r * segments + s];
            if (glm::length(n) < 1e-8f) n = r == 0 ? glm::vec3(0, -1, 0) : glm::vec3(0, 1, 0);  // poles
            n = glm::normalize(n);
            if (glm::dot(n, p - glm::vec3(centre.x, p.y, centre.z)) < 0 && r > 0 && r < rings) n = -n;
            m.normals.push_back(n);
        }
    const auto first = static_cast<std::uint32_t>(m.indices.size());
    for (std::uint32_t r = 0; r < rings; ++r)
        for (std::uint32_t s = 0; s < segments; ++s) {
            const std::uint32_t a = base + r * segments + s, b = base + r * segments + (s + 1) % segments;
            const std::uint32_t c = a + segments, d = b + segments;
            // Counter-clockwise seen from outside: the ring runs anticlockwise seen from above.
            m.indices.insert(m.indices.end(), {a, b, d, a, d, c});
        }
    if (m.submeshes.size() <= submesh) m.submeshes.resize(submesh + 1, {0, 0, submesh});
    // Parts of one submesh are added one after another, so its range only grows at the end.
    submesh_data& sm = m.submeshes[submesh];
    if (sm.index_count == 0) sm.first_index = first;
    sm.index_count += static_cast<std::uint32_t>(m.indices.size()) - first;
}

void add_ellipsoid(mesh_data& m, std::uint32_t submesh, glm::vec3 centre, glm::vec3 radii, std::uint32_t segments,
                   std::uint32_t rings) {
    const float pi = std::numbers::pi_v<float>;
    add_revolved(m, submesh, centre, {radii.x, radii.z}, segments, rings, [=](float t) { return std::sin(pi * t); },
                 [=](float t) { return -radii.y * std::cos(pi * t); });
}

// A vertical cylinder from y0 to y1 with rounded (half-ellipsoid) caps of height `cap`.
void add_limb(mesh_data& m, std::uint32_t submesh, glm::vec2 xz, float y0, float y1, float radius, float cap,
              std::uint32_t segments) {
    const float pi = std::numbers::pi_v<float>;
    const std::uint32_t cap_rings = 3, body_rings = 4, rings = 2 * cap_rings + body_rings;
    auto radius_at = [=](float t) {
        const float r = t * float(rings);
        if (r < float(cap_rings)) return radius * std::sin(0.5f * pi * r / float(cap_rings));
        if (r > float(cap_rings + body_rings)) return radius * std::sin(0.5f * pi * (float(rings) - r) / float(cap_rings));
        return radius;
    };
    auto height_at = [=](float t) {
        const float r = t * float(rings);
        if (r < float(cap_rings)) return y0 + cap - cap * std::cos(0.5f * pi * r / float(cap_rings));
        if (r > float(cap_rings + body_rings)) return y1 - cap + cap * std::cos(0.5f * pi * (float(rings) - r) / float(cap_rings));
        return y0 + cap + (y1 - y0 - 2 * cap) * (r - float(cap_rings)) / float(body_rings);
    };
    add_revolved(m, submesh, {xz.x, 0.0f, xz.y}, {1.0f, 1.0f}, segments, rings, radius_at, height_at);
}

}  // namespace

mesh_data make_figure() {
    mesh_data m;
    m.name = "figure";
    m.materials = {{"skin", {0.86f, 0.70f, 0.58f, 1.0f}, {}},
                   {"shirt", {0.92f, 0.92f, 0.92f, 1.0f}, {}},
                   {"trousers", {0.25f, 0.27f, 0.34f, 1.0f}, {}}};
    // Submesh by submesh, so each material's triangles are one range.
    add_ellipsoid(m, 0, {0.0f, 1.64f, 0.0f}, {0.11f, 0.13f, 0.12f}, 16, 12);  // head
    add_limb(m, 0, {0.27f, 0.0f}, 0.78f, 0.92f, 0.045f, 0.04f, 8);            // hands
    add_limb(m, 0, {-0.27f, 0.0f}, 0.78f, 0.92f, 0.045f, 0.04f, 8);
    add_ellipsoid(m, 1, {0.0f, 1.22f, 0.0f}, {0.21f, 0.30f, 0.13f}, 20, 12);  // torso
    add_limb(m, 1, {0.27f, 0.0f}, 0.90f, 1.46f, 0.055f, 0.05f, 10);           // arms
    add_limb(m, 1, {-0.27f, 0.0f}, 0.90f, 1.46f, 0.055f, 0.05f, 10);
    add_limb(m, 2, {0.1f, 0.0f}, 0.0f, 0.98f, 0.085f, 0.06f, 12);             // legs
    add_limb(m, 2, {-0.1f, 0.0f}, 0.0f, 0.98f, 0.085f, 0.06f, 12);
    add_ellipsoid(m, 2, {0.1f, 0.03f, 0.06f}, {0.06f, 0.035f, 0.11f}, 10, 6);  // feet, forward (+Z)
    add_ellipsoid(m, 2, {-0.1f, 0.03f, 0.06f}, {0.06f, 0.035f, 0.11f}, 10, 6);
    return m;
}

namespace {

enum joint : std::uint16_t { hips, spine, head, upper_arm_l, forearm_l, upper_arm_r, forearm_r, thigh_l, shin_l, thigh_r, shin_r };
constexpr float elbow_y = 1.18f, knee_y = 0.50f, hip_y = 0.95f;

// 0 below lo, 1 above hi, smooth between.
float ramp(float y, float lo, float hi) { return glm::smoothstep(lo, hi, y); }

glm::vec4 quat_x(float a) { return {std::sin(0.5f * a), 0.0f, 0.0f, std::cos(0.5f * a)}; }
glm::vec4 quat_y(float a) { return {0.0f, std::sin(0.5f * a), 0.0f, std::cos(0.5f * a)}; }
glm::vec4 quat_z(float a) { return {0.0f, 0.0f, std::sin(0.5f * a), std::cos(0.5f * a)}; }

// A channel keyed `keys + 1` times over [0, duration] (the last key equal to the first, so it
// loops), linear, with value(phase) for phase in [0, 2 pi].
template <class Value>
animation_channel keyed(std::uint32_t node, channel_path path, float duration, Value value) {
    constexpr int keys = 16;
    animation_channel c{node, path, interpolation::linear, {}, {}};
    for (int k = 0; k <= keys; ++k) {
        c.times.push_back(duration * float(k) / float(keys));
        c.values.push_back(value(2.0f * std::numbers::pi_v<float> * float(k % keys) / float(keys)));
    }
    return c;
}

}  // namespace

animated_model make_walker() {
    animated_model out;
    out.mesh = make_figure();
    out.mesh.name = "walker";
    mesh_data& m = out.mesh;
    // The skeleton, bound where it stands: each joint's rest is its offset from its parent.
    struct bone {
        const char* name;
        int parent;
        glm::vec3 at;  // in the figure's space
    };
    const bone bones[] = {{"hips", -1, {0, hip_y, 0}},          {"spine", hips, {0, 1.10f, 0}},
                          {"head", spine, {0, 1.50f, 0}},         {"upper_arm.L", spine, {0.27f, 1.44f, 0}},
                          {"forearm.L", upper_arm_l, {0.27f, elbow_y, 0}}, {"upper_arm.R", spine, {-0.27f, 1.44f, 0}},
                          {"forearm.R", upper_arm_r, {-0.27f, elbow_y, 0}}, {"thigh.L", hips, {0.1f, hip_y, 0}},
                          {"shin.L", thigh_l, {0.1f, knee_y, 0}},   {"thigh.R", hips, {-0.1f, hip_y, 0}},
                          {"shin.R", thigh_r, {-0.1f, knee_y, 0}}};
    for (std::uint32_t j = 0; j < std::size(bones); ++j) {
        const bone& b = bones[j];
        node_transform rest;
        rest.translation = b.parent < 0 ? b.at : b.at - bones[b.parent].at;
        out.skeleton.nodes.push_back({b.name, b.parent, rest});
        out.skeleton.joint_nodes.push_back(j);
        out.skeleton.inverse_bind.push_back(glm::translate(glm::mat4(1.0f), -b.at));
    }
    // Weights, part by part (each part's vertices are its own; the submesh says which material).
    std::vector<std::uint32_t> submesh_of(m.positions.size(), 0);
    for (std::uint32_t s = 0; s < m.submeshes.size(); ++s)
        for (std::uint32_t k = 0; k < m.submeshes[s].index_count; ++k) submesh_of[m.indices[m.submeshes[s].first_index + k]] = s;
    m.joints.resize(m.positions.size());
    m.weights.resize(m.positions.size());
    for (std::size_t i = 0; i < m.positions.size(); ++i) {
        const glm::vec3 p = m.positions[i];
        const bool left = p.x > 0;
        auto two = [&](std::uint16_t lower, std::uint16_t upper, float t) {
            m.joints[i] = {upper, lower, 0, 0};
            m.weights[i] = {t, 1.0f - t, 0.0f, 0.0f};
        };
        switch (submesh_of[i]) {
            case 0:  // head, or hands
                if (p.y > 1.4f) two(head, head, 1.0f);
                else two(left ? forearm_l : forearm_r, left ? forearm_l : forearm_r, 1.0f);
                break;
            case 1:  // torso, or arms
                if (std::fabs(p.x) > 0.213f)
                    two(left ? forearm_l : forearm_r, left ? upper_arm_l : upper_arm_r, ramp(p.y, elbow_y - 0.05f, elbow_y + 0.05f));
                else
                    two(hips, spine, ramp(p.y, 1.0f, 1.15f));
                break;
            default:  // legs and feet
                two(left ? shin_l : shin_r, left ? thigh_l : thigh_r, ramp(p.y, knee_y - 0.06f, knee_y + 0.06f));
                break;
        }
    }
    // The walk: legs swinging +-26 degrees, the knee bending through the swing, arms against the
    // legs, the hips bobbing twice a stride and the spine turning with the shoulders.
    animation_clip walk{"walk", 1.0f, {}};
    const float swing = 0.45f;
    walk.channels.push_back(keyed(thigh_l, channel_path::rotation, 1.0f, [&](float a) { return quat_x(-swing * std::sin(a)); }));
    walk.channels.push_back(keyed(thigh_r, channel_path::rotation, 1.0f, [&](float a) { return quat_x(swing * std::sin(a)); }));
    walk.channels.push_back(keyed(shin_l, channel_path::rotation, 1.0f, [](float a) {
        const float c = std::max(0.0f, std::cos(a));
        return quat_x(0.8f * c * c);
    }));
    walk.channels.push_back(keyed(shin_r, channel_path::rotation, 1.0f, [](float a) {
        const float c = std::max(0.0f, -std::cos(a));
        return quat_x(0.8f * c * c);
    }));
    walk.channels.push_back(keyed(upper_arm_l, channel_path::rotation, 1.0f, [](float a) { return quat_x(0.35f * std::sin(a)); }));
    walk.channels.push_back(keyed(upper_arm_r, channel_path::rotation, 1.0f, [](float a) { return quat_x(-0.35f * std::sin(a)); }));
    walk.channels.push_back(keyed(forearm_l, channel_path::rotation, 1.0f, [](float a) { return quat_x(-0.3f - 0.1f * std::sin(a)); }));
    walk.channels.push_back(keyed(forearm_r, channel_path::rotation, 1.0f, [](float a) { return quat_x(-0.3f + 0.1f * std::sin(a)); }));
    walk.channels.push_back(keyed(spine, channel_path::rotation, 1.0f, [](float a) { return quat_y(0.08f * std::sin(a)); }));
    walk.channels.push_back(keyed(hips, channel_path::translation, 1.0f, [](float a) {
        return glm::vec4(0.0f, hip_y - 0.02f + 0.02f * std::cos(2.0f * a), 0.0f, 0.0f);
    }));
    // The idle: breathing, a look about, the arms hanging a little out and bent.
    animation_clip idle{"idle", 2.0f, {}};
    idle.channels.push_back(keyed(spine, channel_path::rotation, 2.0f, [](float a) { return quat_x(0.03f * std::sin(a)); }));
    idle.channels.push_back(keyed(head, channel_path::rotation, 2.0f, [](float a) { return quat_y(0.35f * std::sin(a)); }));
    idle.channels.push_back(keyed(upper_arm_l, channel_path::rotation, 2.0f, [](float a) { return quat_z(0.06f + 0.02f * std::sin(a)); }));
    idle.channels.push_back(keyed(upper_arm_r, channel_path::rotation, 2.0f, [](float a) { return quat_z(-0.06f - 0.02f * std::sin(a)); }));
    idle.channels.push_back(keyed(forearm_l, channel_path::rotation, 2.0f, [](float) { return quat_x(-0.15f); }));
    idle.channels.push_back(keyed(forearm_r, channel_path::rotation, 2.0f, [](float) { return quat_x(-0.15f); }));
    out.clips = {walk, idle};
    return out;
}

}  // namespace pace::pacemark
