// Scenes of the metallic-roughness programs (shaders/pbr.frag): spheres over metallic x
// roughness, as Khronos's MetalRoughSpheres, and a panel of the texture maps, alpha modes and
// sides. Their probes come from the glTF 2.0 specification's BRDF (appendix B) evaluated here
// on the CPU, in double precision and written from the specification's formulas, not from the
// program's.
#include <cmath>
#include <numbers>
#include <span>

#include "pace/assets/animation_bake.hpp"
#include "pace/assets/impostor_bake.hpp"
#include "pace/assets/metallic_roughness.hpp"
#include "pace/frame/instance_set.hpp"
#include "pace/frame/instance.hpp"
#include "pace/scenes/pacemark_scene.hpp"
#include "renderer_scene.hpp"
#include "uv_sphere.hpp"
#include "scene.hpp"

namespace pace::conformance {

namespace {

using dvec3 = glm::dvec3;

// The spheres' lights: a sun in front (upper left, behind the camera) for the lower grid and
// one behind them (upper right) for the upper grid, whose grazing rims show the Fresnel term;
// the camera is orthographic, from +z.
const pbr_lighting lights[2] = {{.towards_sun = {-0.35f, 0.5f, 0.8f}}, {.towards_sun = {0.3f, 0.55f, -0.78f}}};
const glm::dvec3 eye{2.5, 5.0, 10.0};

// The specification's BRDF with Pace's lights (metallic_roughness.hpp, pbr.frag's comment):
// the sun's radiance times (f_diffuse + f_specular) times n.l, the hemisphere ambient on the
// diffuse colour plus f0 times the occlusion, and the emission; then sRGB-encoded.
struct surface {
    dvec3 base{1.0};
    double metallic = 0.0, roughness = 1.0, occlusion = 1.0;
    dvec3 emissive{0.0};
};

double encode_srgb(double c) {
    c = std::clamp(c, 0.0, 1.0);
    return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

rgba8 shade(const surface& s, dvec3 n, dvec3 v, const pbr_lighting& light, double alpha_out = 1.0) {
    const dvec3 l = glm::normalize(dvec3(light.towards_sun));
    const dvec3 h = glm::normalize(l + v);
    const double r = std::clamp(s.roughness, 0.045, 1.0);
    const double a = r * r, a2 = a * a;
    const double nl = std::clamp(glm::dot(n, l), 0.0, 1.0), nv = std::clamp(glm::dot(n, v), 1e-4, 1.0);
    const double nh = std::clamp(glm::dot(n, h), 0.0, 1.0), vh = std::clamp(glm::dot(v, h), 0.0, 1.0);
    const dvec3 black(0.0);
    const dvec3 c_diff = glm::mix(s.base, black, s.metallic);
    const dvec3 f0 = glm::mix(dvec3(0.04), s.base, s.metallic);
    const dvec3 f = f0 + (1.0 - f0) * std::pow(1.0 - vh, 5.0);
    const double d = a2 / (std::numbers::pi * std::pow(nh * nh * (a2 - 1.0) + 1.0, 2.0));
    // Smith joint GGX: V = G / (4 |n.l| |n.v|), as the specification writes it.
    const double vis = 1.0 / ((nl + std::sqrt(a2 + (1.0 - a2) * nl * nl)) * (nv + std::sqrt(a2 + (1.0 - a2) * nv * nv)));
    const dvec3 f_diffuse = (1.0 - f) * c_diff / std::numbers::pi;
    const dvec3 f_specular = f * d * vis;
    const dvec3 sun = dvec3(light.sun_color) * double(light.sun_intensity) * nl;
    const dvec3 hemisphere = glm::mix(dvec3(light.ground), dvec3(light.sky), n.y * 0.5 + 0.5);
    const dvec3 color = (f_diffuse + f_specular) * sun + hemisphere * (c_diff + f0) * s.occlusion + s.emissive;
    return to_rgba8({float(encode_srgb(color.r)), float(encode_srgb(color.g)), float(encode_srgb(color.b)), float(alpha_out)});
}

// 5 x 5 spheres of 32 pixels' cell over 160 x 160: metallic 0 to 1 left to right, roughness
// 0 to 1 bottom to top (the first row is held at 0.045). A warm base colour, so the metals
// tint their reflection and the dielectrics do not.
constexpr int grid = 5;
constexpr double cell = 1.0, radius = 0.42;
const dvec3 sphere_base{0.90, 0.60, 0.30};
double metallic_of(int column) { return double(column) / (grid - 1); }
double roughness_of(int row) { return double(row) / (grid - 1); }

// The material of a sphere: its grid's row and column.
material_data sphere_material(int row, int column) {
    material_data md{.name = std::string("m").append(std::to_string(row)).append(std::to_string(column))};
    md.diffuse = glm::vec4(glm::vec3(sphere_base), 1.0f);
    md.metallic = float(metallic_of(column)), md.roughness = float(roughness_of(row));
    md.metallic_roughness = true;
    return md;
}
// The centre of a sphere of grid `half` (0: lit from the front, 1: from behind).
dvec3 sphere_centre(int half, int row, int column) { return {(column + 0.5) * cell, (row + 0.5 + grid * half) * cell, 0.0}; }

result<image_rgba8> draw_metal_rough_spheres(scene_kit& k) {
    renderer_scene rs(k);
    mesh_data ball = test::uv_sphere(48, 96);
    for (int row = 0; row < grid; ++row)
        for (int column = 0; column < grid; ++column) ball.materials.push_back(sphere_material(row, column));
    ball.submeshes = {{0, std::uint32_t(ball.indices.size()), 0}};
    prepare_for_pbr(ball);
    std::unique_ptr<pbr_materials> materials[2];
    for (int half = 0; half < 2; ++half) {
        auto made = pbr_materials::create(k.get_backend(), rs.db, ball.materials,
                                          {.name = half ? "spheres.behind" : "spheres.front", .format = interleaved_format(ball), .light = lights[half]});
        if (!made) return made.err();
        materials[half] = std::move(*made);
    }
    auto mesh = rs.db.add_mesh(ball, std::span(materials[0]->materials().data(), 1));
    if (!mesh) return mesh.err();
    for (int half = 0; half < 2; ++half)
        for (int row = 0; row < grid; ++row)
            for (int column = 0; column < grid; ++column)
                rs.r.submit(instance(*mesh,
                                     glm::translate(glm::mat4(1.0f), glm::vec3(sphere_centre(half, row, column))) *
                                         glm::scale(glm::mat4(1.0f), glm::vec3(float(radius))),
                                     materials[half]->materials()[std::size_t(row * grid + column)]));
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at(glm::vec3(eye), {float(eye.x), float(eye.y), 0.0f});
    rs.world->camera.set_orthographic(-2.5f, 2.5f, -5.0f, 5.0f, 1.0f, 20.0f);
    if (status st = rs.r.render(); !st) return st.err();
    return k.read();
}

// What the pixel (x, y) of an orthographic frame from +z (`ppu` pixels a world unit from the
// origin) shows of `m` placed at `centre` scaled by `r`: the rasterizer's inputs, the front-most
// triangle's normal interpolated at the pixel's centre (so the probe tests the shading, not the
// tessellation), and the direction to the eye from the point it interpolates.
struct seen {
    dvec3 n, v;
    glm::dvec2 uv{0.0};
    bool hit = false;
};
// `triangles`: the first indices of the triangles that may cover the pixel.
seen on_mesh(const mesh_data& m, std::span<const std::size_t> triangles, double x, double y, double ppu, dvec3 centre, double r) {
    const glm::dvec2 q((x + 0.5) / ppu, (y + 0.5) / ppu);
    seen best;
    double depth = -1e30;
    for (const std::size_t t : triangles) {
        dvec3 p[3];
        for (int k = 0; k < 3; ++k) p[k] = centre + r * dvec3(m.positions[m.indices[t + std::size_t(k)]]);
        const double area = (p[1].x - p[0].x) * (p[2].y - p[0].y) - (p[2].x - p[0].x) * (p[1].y - p[0].y);
        if (area <= 0.0) continue;  // facing away (culled)
        double w[3];
        for (int k = 0; k < 3; ++k) {
            const dvec3 &a = p[(k + 1) % 3], &b = p[(k + 2) % 3];
            w[k] = ((b.x - a.x) * (q.y - a.y) - (q.x - a.x) * (b.y - a.y)) / area;
        }
        if (w[0] < 0.0 || w[1] < 0.0 || w[2] < 0.0) continue;
        const dvec3 point = w[0] * p[0] + w[1] * p[1] + w[2] * p[2];
        if (point.z <= depth) continue;
        depth = point.z;
        dvec3 n(0.0);
        glm::dvec2 uv(0.0);
        for (int k = 0; k < 3; ++k) {
            n += w[k] * dvec3(m.normals[m.indices[t + std::size_t(k)]]);
            if (!m.uvs.empty()) uv += w[k] * glm::dvec2(m.uvs[m.indices[t + std::size_t(k)]]);
        }
        best = {glm::normalize(n), glm::normalize(eye - point), uv, true};
    }
    return best;
}

std::vector<probe> sphere_probes() {
    std::vector<probe> out;
    constexpr double ppu = 32.0;  // pixels a unit
    constexpr std::uint32_t rings = 48, segments = 96;
    const mesh_data ball = test::uv_sphere(rings, segments);
    // The triangles of each (ring, segment) cell of the sphere, so a pixel's search tests the few
    // around its point rather than all of them (the probes are made whenever the suite starts).
    std::vector<std::vector<std::size_t>> cells(rings * segments);
    for (std::size_t t = 0; t + 2 < ball.indices.size(); t += 3) {
        const std::uint32_t a = ball.indices[t];
        cells[(a / (segments + 1)) * segments + a % (segments + 1) % segments].push_back(t);
    }
    // The cells around the point of the sphere (unit, about `c`) under pixel (x, y), and the ones beside them.
    auto candidates = [&](double x, double y, dvec3 c) {
        std::vector<std::size_t> out;
        const double ux = std::clamp(((x + 0.5) / ppu - c.x) / radius, -1.0, 1.0), uy = std::clamp(((y + 0.5) / ppu - c.y) / radius, -1.0, 1.0);
        const double uz = std::sqrt(std::max(0.0, 1.0 - ux * ux - uy * uy));
        const int ring = int(std::acos(uy) / std::numbers::pi * rings);
        const int segment = int(std::floor(std::atan2(ux, uz) / (2.0 * std::numbers::pi) * segments));
        for (int di = -1; di <= 1; ++di)
            for (int dj = -1; dj <= 1; ++dj) {
                const int i = ring + di, j = ((segment + dj) % int(segments) + int(segments)) % int(segments);
                if (i < 0 || i >= int(rings)) continue;
                const std::vector<std::size_t>& cell = cells[std::size_t(i) * segments + std::size_t(j)];
                out.insert(out.end(), cell.begin(), cell.end());
            }
        return out;
    };
    // Per sphere lit from the front: its centre, the highlight's peak (where the normal is the
    // half vector) and a point turned from the sun, lit by the ambient alone; lit from behind:
    // the peak (at a grazing angle, where Fresnel rises) and two points of the rim.
    const char* where[2][3] = {{"centre", "the highlight's peak", "turned from the sun"},
                               {"the highlight's peak, lit from behind", "the top rim, lit from behind", "the upper right rim, lit from behind"}};
    for (int half = 0; half < 2; ++half)
    for (int row = 0; row < grid; ++row)
        for (int column = 0; column < grid; ++column) {
            const pbr_lighting& light = lights[half];
            const dvec3 c = sphere_centre(half, row, column), l = glm::normalize(dvec3(light.towards_sun));
            dvec3 peak = glm::normalize(l + glm::normalize(eye - c));
            for (int i = 0; i < 8; ++i) peak = glm::normalize(l + glm::normalize(eye - (c + radius * peak)));
            const glm::dvec2 offsets[2][3] = {{{0.0, 0.0}, glm::dvec2(peak) * radius, {0.17, -0.20}},
                                              {glm::dvec2(peak) * radius, {0.0, 0.36}, {0.24, 0.28}}};
            for (int o = 0; o < 3; ++o) {
                const surface sf{.base = sphere_base, .metallic = metallic_of(column), .roughness = roughness_of(row)};
                // The pixel within two of the point where a quarter of a pixel's move changes the
                // colour least (a smooth sphere's highlight falls from white to the base within a
                // pixel or two): the probe holds its value within 2/255 and that change.
                const auto x0 = int((c.x + offsets[half][o].x) * ppu), y0 = int((c.y + offsets[half][o].y) * ppu);
                int best = 1 << 30;
                probe chosen;
                for (int dy = -2; dy <= 2; ++dy)
                    for (int dx = -2; dx <= 2; ++dx) {
                        const auto x = std::uint32_t(x0 + dx), y = std::uint32_t(y0 + dy);
                        const seen s = on_mesh(ball, candidates(x, y, c), x, y, ppu, c, radius);
                        if (!s.hit) continue;
                        const rgba8 expected = shade(sf, s.n, s.v, light);
                        int slope = 0;
                        for (const glm::dvec2 d : {glm::dvec2(-0.25, 0), glm::dvec2(0.25, 0), glm::dvec2(0, -0.25), glm::dvec2(0, 0.25)}) {
                            const seen near = on_mesh(ball, candidates(x + d.x, y + d.y, c), x + d.x, y + d.y, ppu, c, radius);
                            if (!near.hit) slope = 255;
                            const rgba8 e = shade(sf, near.n, near.v, light);
                            slope = std::max({slope, std::abs(e.r - expected.r), std::abs(e.g - expected.g), std::abs(e.b - expected.b)});
                        }
                        const int rank = slope * 16 + dx * dx + dy * dy;  // least change, then nearest
                        if (rank >= best) continue;
                        best = rank;
                        char what[96];
                        std::snprintf(what, sizeof what, "metallic %.2f roughness %.2f, %s", metallic_of(column), roughness_of(row), where[half][o]);
                        chosen = {x, y, expected, 2 + slope, what};
                    }
                out.push_back(chosen);
            }
        }
    return out;
}

// The maps, alpha modes and sides, one unit panel each in a 4 x 2 grid of 48-pixel cells,
// seen from +z: a normal texture tilting the normal, an occlusion texture, an emissive texture,
// a metallic-roughness texture, alpha MASK (the left half of the texture's alpha is 0), alpha
// BLEND over a red panel, a double-sided panel turned away (lit as its back's normal), and a
// panel tilted 75 degrees from the camera with the sun grazing it from the other side, where
// Schlick's Fresnel is a third of the reflection. A single-sided panel turned away behind the
// mask's discarded half is culled.
constexpr double map_ppu = 48.0;
const pbr_lighting map_light{.towards_sun = {-0.3f, 0.4f, 0.87f}};
const double tilt = 75.0 * std::numbers::pi / 180.0;
const pbr_lighting grazing_light{.towards_sun = {0.0f, float(-std::sin(2.0 * tilt)), float(std::cos(2.0 * tilt))}};
const dvec3 map_eye{2.0, 1.0, 10.0};
const dvec3 map_base{0.8, 0.8, 0.8};

std::shared_ptr<const image_rgba8> solid_image(rgba8 left, rgba8 right) {
    auto image = std::make_shared<image_rgba8>();
    image->width = 4, image->height = 4;
    for (std::uint32_t y = 0; y < 4; ++y)
        for (std::uint32_t x = 0; x < 4; ++x) {
            const rgba8 c = x < 2 ? left : right;
            image->pixels.insert(image->pixels.end(), {c.r, c.g, c.b, c.a});
        }
    return image;
}
double decode_srgb(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

struct panel {
    material_data material;
    glm::dvec2 cell;  // the grid cell (column, row)
    double angle = 0.0;  // about x: the panel's normal turned from +z towards -y
    int light = 0;  // 0: map_light, 1: grazing_light
};

std::vector<panel> map_panels() {
    auto md = [](const char* name) {
        material_data m{.name = name};
        m.diffuse = glm::vec4(glm::vec3(map_base), 1.0f);
        m.metallic = 0.0f, m.roughness = 0.5f;
        m.metallic_roughness = true;
        return m;
    };
    std::vector<panel> out;
    panel normal{md("normal"), {0, 1}};
    normal.material.normal_image = solid_image({200, 160, 220, 255}, {200, 160, 220, 255});
    normal.material.normal_scale = 0.8f;
    out.push_back(normal);
    panel occlusion{md("occlusion"), {1, 1}};
    occlusion.material.occlusion_image = solid_image({96, 0, 0, 255}, {96, 0, 0, 255});
    occlusion.material.occlusion_strength = 0.75f;
    out.push_back(occlusion);
    panel emissive{md("emissive"), {2, 1}};
    emissive.material.emissive_image = solid_image({255, 128, 0, 255}, {255, 128, 0, 255});
    emissive.material.emissive = {0.5f, 0.5f, 0.5f};
    out.push_back(emissive);
    panel mr{md("metallic_roughness"), {3, 1}};
    mr.material.metallic_roughness_image = solid_image({0, 100, 255, 255}, {0, 100, 255, 255});
    mr.material.metallic = 1.0f, mr.material.roughness = 1.0f;
    out.push_back(mr);
    panel mask{md("mask"), {0, 0}};
    mask.material.diffuse_image = solid_image({255, 255, 255, 0}, {255, 255, 255, 255});
    mask.material.alpha_mode = alpha_mode::mask;
    out.push_back(mask);
    panel behind{md("behind_blend"), {1, 0}};
    behind.material.diffuse = {1.0f, 0.0f, 0.0f, 1.0f};
    out.push_back(behind);
    panel blend{md("blend"), {1, 0}};
    blend.material.diffuse = {0.2f, 0.4f, 1.0f, 0.5f};
    blend.material.alpha_mode = alpha_mode::blend;
    out.push_back(blend);
    panel two_sided{md("double_sided"), {2, 0}, std::numbers::pi};
    two_sided.material.double_sided = true;
    out.push_back(two_sided);
    panel grazing{md("grazing"), {3, 0}, tilt, 1};
    grazing.material.metallic = 0.0f, grazing.material.roughness = 0.3f;
    out.push_back(grazing);
    return out;
}

// A panel's place: its cell's centre (the blended one in front of the panel it covers), turned.
glm::dmat4 panel_transform(const panel& p) {
    const double z = p.material.alpha_mode == alpha_mode::blend ? 0.5 : 0.0;
    return glm::translate(glm::dmat4(1.0), dvec3(p.cell.x + 0.5, p.cell.y + 0.5, z)) *
           glm::rotate(glm::dmat4(1.0), p.angle, dvec3(1, 0, 0)) * glm::scale(glm::dmat4(1.0), dvec3(0.8));
}

// The single-sided panel turned away: behind the left (discarded) half of the mask's panel, low.
glm::dmat4 away_transform() {
    return glm::translate(glm::dmat4(1.0), dvec3(0.3, 0.3, -0.5)) * glm::rotate(glm::dmat4(1.0), std::numbers::pi, dvec3(1, 0, 0)) *
           glm::scale(glm::dmat4(1.0), dvec3(0.2));
}

result<image_rgba8> draw_pbr_maps(scene_kit& k) {
    renderer_scene rs(k);
    const std::vector<panel> panels = map_panels();
    mesh_data quad = unit_quad();
    quad.normals.assign(4, {0, 0, 1});
    quad.uvs = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    prepare_for_pbr(quad);
    std::unique_ptr<pbr_materials> sets[2];
    std::vector<material_data> looks;
    for (const panel& p : panels) looks.push_back(p.material);
    for (int l = 0; l < 2; ++l) {
        auto made = pbr_materials::create(k.get_backend(), rs.db, looks,
                                          {.name = l ? "maps.grazing" : "maps", .format = interleaved_format(quad), .light = l ? grazing_light : map_light});
        if (!made) return made.err();
        sets[l] = std::move(*made);
    }
    auto mesh = rs.db.add_mesh(quad, std::span(sets[0]->materials().data(), 1));
    if (!mesh) return mesh.err();
    for (std::size_t i = 0; i < panels.size(); ++i)
        rs.r.submit(instance(*mesh, glm::mat4(panel_transform(panels[i])), sets[panels[i].light]->materials()[i]));
    // A single-sided panel turned away, behind the mask's discarded half: culled.
    panel away = panels[7];
    away.material.double_sided = false;
    auto single_set = pbr_materials::create(k.get_backend(), rs.db, std::span(&away.material, 1), {.name = "maps.single", .format = interleaved_format(quad), .light = map_light});
    if (!single_set) return single_set.err();
    rs.r.submit(instance(*mesh, glm::mat4(away_transform()), (*single_set)->materials()[0]));
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at(glm::vec3(map_eye), {float(map_eye.x), float(map_eye.y), 0.0f});
    rs.world->camera.set_orthographic(-2.0f, 2.0f, -1.0f, 1.0f, 1.0f, 20.0f);
    if (status st = rs.r.render(); !st) return st.err();
    return k.read();
}

std::vector<probe> map_probes() {
    std::vector<probe> out;
    const std::vector<panel> panels = map_panels();
    auto at = [&](const panel& p, double fu, double fv, surface sf, dvec3 shading_normal, const char* what, rgba8 over = {0, 0, 0, 0}, double alpha = 1.0) {
        // The panel's point at (u, v) of its face, and the pixel over it.
        const glm::dmat4 t = panel_transform(p);
        const dvec3 point = dvec3(t * glm::dvec4(fu - 0.5, fv - 0.5, 0.0, 1.0));
        const auto x = std::uint32_t(point.x * map_ppu), y = std::uint32_t(point.y * map_ppu);
        // The pixel's centre on the panel's plane (orthographic from +z).
        const dvec3 n_face = glm::normalize(dvec3(t * glm::dvec4(0, 0, 1, 0)));
        const double px = (x + 0.5) / map_ppu, py = (y + 0.5) / map_ppu;
        const double pz = point.z - (n_face.x * (px - point.x) + n_face.y * (py - point.y)) / n_face.z;
        const dvec3 v = glm::normalize(map_eye - dvec3(px, py, pz));
        rgba8 c = shade(sf, shading_normal, v, p.light ? grazing_light : map_light, alpha);
        if (alpha < 1.0) {  // blended in the target's encoding over what is behind
            auto mixc = [&](std::uint8_t src, std::uint8_t dst) { return std::uint8_t(std::lround(src / 255.0 * alpha * 255.0 + dst * (1.0 - alpha))); };
            c = {mixc(c.r, over.r), mixc(c.g, over.g), mixc(c.b, over.b), 255};
        }
        out.push_back({x, y, c, 2, what});
    };
    const surface plain{.base = map_base, .metallic = 0.0, .roughness = 0.5};
    const dvec3 forward(0, 0, 1);
    {  // the normal texture: (t.xy * scale, t.z) in the tangent frame (+u, +v, +z)
        const glm::dvec3 t = glm::dvec3(200, 160, 220) / 255.0 * 2.0 - 1.0;
        at(panels[0], 0.5, 0.5, plain, glm::normalize(dvec3(t.x * 0.8, t.y * 0.8, t.z)), "normal texture, scale 0.8");
    }
    {
        surface sf = plain;
        sf.occlusion = 1.0 + 0.75 * (96.0 / 255.0 - 1.0);
        at(panels[1], 0.5, 0.5, sf, forward, "occlusion texture, strength 0.75");
    }
    {
        surface sf = plain;
        sf.emissive = 0.5 * dvec3(decode_srgb(1.0), decode_srgb(128.0 / 255.0), 0.0);
        at(panels[2], 0.5, 0.5, sf, forward, "emissive texture (sRGB) x factor 0.5");
    }
    {
        const surface sf{.base = map_base, .metallic = 1.0, .roughness = 100.0 / 255.0};
        at(panels[3], 0.5, 0.5, sf, forward, "metallic-roughness texture: metallic 1, roughness 0.39");
    }
    at(panels[4], 0.8, 0.5, plain, forward, "alpha mask: alpha 1 drawn");
    out.push_back({std::uint32_t(0.3 * map_ppu), std::uint32_t(0.7 * map_ppu), {0, 0, 0, 255}, 0, "alpha mask: alpha 0 discarded"});
    out.push_back({std::uint32_t(0.3 * map_ppu), std::uint32_t(0.3 * map_ppu), {0, 0, 0, 255}, 0,
                   "single-sided, turned away (behind the mask's discarded half): culled"});
    {
        const surface red{.base = {1, 0, 0}, .metallic = 0.0, .roughness = 0.5};
        // The red panel as the blended one finds it, then the blend.
        const dvec3 v = glm::normalize(map_eye - dvec3(1.5, 0.5, 0.0));
        const rgba8 under = shade(red, forward, v, map_light);
        const surface blue{.base = {0.2, 0.4, 1.0}, .metallic = 0.0, .roughness = 0.5};
        at(panels[6], 0.5, 0.5, blue, forward, "alpha blend 0.5 over the red panel", under, 0.5);
    }
    at(panels[7], 0.5, 0.5, plain, forward, "double-sided, turned away: its back lit");
    {
        const surface sf{.base = map_base, .metallic = 0.0, .roughness = 0.3};
        const dvec3 n = glm::normalize(dvec3(panel_transform(panels[8]) * glm::dvec4(0, 0, 1, 0)));
        at(panels[8], 0.5, 0.5, sf, n, "tilted 75 degrees, the sun grazing from the other side (Fresnel)");
    }
    return out;
}

// Morph targets through skinned_pbr: a quad whose one target lifts its top edge by 0.5, its
// weight animated 0 to 1 over a second (rest weight 0.25, so the mesh stands a quarter lifted);
// three instances posed at t = 0, 0.5 and 0.9 in one instanced draw (the clip loops: 1 is 0), lit by their emission alone
// (a black metal: no diffuse, no reflection), so each covers exactly its lifted height.
// Orthographic over x in [-1.5, 1.5], y in [-1, 1]: 32 pixels a unit.
const glm::vec3 morph_glow{1.0f, 0.5f, 0.25f};
constexpr float morph_times[3] = {0.0f, 0.5f, 0.9f};
animated_model morph_quad() {
    animated_model m;
    mesh_data& q = m.mesh;
    q.name = "morph_quad";
    q.positions = {{-0.4f, -0.5f, 0}, {0.4f, -0.5f, 0}, {0.4f, 0.0f, 0}, {-0.4f, 0.0f, 0}};
    q.normals.assign(4, {0, 0, 1});
    q.indices = {0, 1, 2, 0, 2, 3};
    q.submeshes = {{0, 6, 0}};
    q.joints.assign(4, glm::u16vec4(0));
    q.weights.assign(4, glm::vec4(1, 0, 0, 0));
    q.morph_targets = {{.positions = {{0, 0, 0}, {0, 0, 0}, {0, 0.5f, 0}, {0, 0.5f, 0}}, .normals = std::vector<glm::vec3>(4, glm::vec3(0.0f))}};
    // The mesh holds the rest weight (0.25 of the lift), as the importer leaves it.
    for (std::size_t v = 2; v < 4; ++v) q.positions[v].y += 0.25f * 0.5f;
    material_data glow{.name = "glow", .diffuse = {0, 0, 0, 1}};
    glow.metallic = 1.0f, glow.emissive = morph_glow, glow.metallic_roughness = true;
    q.materials = {glow};
    m.skeleton.nodes = {{"root", -1, {}}};
    m.skeleton.joint_nodes = {0};
    m.skeleton.inverse_bind = {glm::mat4(1.0f)};
    m.skeleton.morph_rest = {0.25f};
    animation_clip grow{"grow", 1.0f, {}};
    grow.channels.push_back({.node = 0, .path = channel_path::weights, .times = {0.0f, 1.0f}, .values = {glm::vec4(0.0f), glm::vec4(1, 0, 0, 0)}});
    m.clips = {grow};
    return m;
}

result<image_rgba8> draw_morph_targets(scene_kit& k) {
    renderer_scene rs(k);
    animated_model model = morph_quad();
    prepare_for_pbr(model.mesh);
    auto palette = bake_palette(model.skeleton, model.clips);
    if (!palette) return palette.err();
    auto deltas = bake_morph_deltas(model.mesh, model.skeleton.joint_count());
    if (!deltas) return deltas.err();
    auto palette_texture = k.get_backend().create_texture(palette->texture("morph.palette"));
    if (!palette_texture) return palette_texture.err();
    auto delta_texture = k.get_backend().create_texture(deltas->texture("morph.deltas"));
    if (!delta_texture) return delta_texture.err();
    struct release {
        backend& b;
        texture_handle a, c;
        ~release() {
            (void)b.finish();
            (void)b.destroy(a), (void)b.destroy(c);
        }
    } done{k.get_backend(), *palette_texture, *delta_texture};
    auto materials = pbr_materials::create(k.get_backend(), rs.db, model.mesh.materials,
                                           {.name = "morph", .format = interleaved_format(model.mesh), .palette = *palette_texture,
                                            .morphs = *delta_texture});
    if (!materials) return materials.err();
    auto mesh = rs.db.add_mesh(model.mesh, (*materials)->per_submesh(model.mesh));
    if (!mesh) return mesh.err();
    // The bounds of every pose: the lifted edge at weight 1.
    auto set = instance_set::create(rs.db, {.levels = {{.mesh = *mesh}}});
    if (!set) return set.err();
    set->lod = false;
    for (int i = 0; i < 3; ++i)
        set->add({.position = {float(i - 1), 0.0f, 0.0f}, .animation = {.clip = 0, .start = morph_times[i], .speed = 0.0f}});
    rs.r.submit(*set);
    rs.world->clear_color = {0, 0, 0, 1};
    rs.world->camera.look_at({0, 0, 5}, {0, 0, 0});
    rs.world->camera.set_orthographic(-1.5f, 1.5f, -1.0f, 1.0f, 1.0f, 10.0f);
    if (status st = rs.r.render(); !st) return st.err();
    if (!k.failed() && rs.r.stats().draws != 1)
        return make_error(log_code::invalid_argument, "three posed quads drew " + std::to_string(rs.r.stats().draws) + " batches; expected one");
    return k.read();
}

std::vector<probe> morph_probes() {
    const rgba8 glow = to_rgba8({float(encode_srgb(morph_glow.r)), float(encode_srgb(morph_glow.g)), float(encode_srgb(morph_glow.b)), 1.0f});
    const rgba8 black{0, 0, 0, 255};
    // Instance i's top edge is lifted by 0.5 times its weight (its time): y = 0, 0.25 and 0.45.
    auto at = [](float x, float y) { return std::pair{std::uint32_t((x + 1.5f) * 32.0f), std::uint32_t((y + 1.0f) * 32.0f)}; };
    std::vector<probe> out;
    const float tops[3] = {0.5f * morph_times[0], 0.5f * morph_times[1], 0.5f * morph_times[2]};
    for (int i = 0; i < 3; ++i) {
        const auto [x, inside] = at(float(i - 1), tops[i] - 0.06f);
        const auto [x2, above] = at(float(i - 1), tops[i] + 0.06f);
        char what[96];
        std::snprintf(what, sizeof what, "weight %.2f: just below the lifted edge (y = %.2f)", double(morph_times[i]), double(tops[i]));
        out.push_back({x, inside, glow, 2, what});
        std::snprintf(what, sizeof what, "weight %.2f: just above it", double(morph_times[i]));
        out.push_back({x2, above, black, 0, what});
    }
    return out;
}

// A metallic-roughness impostor (impostor_pbr): the shaded box baked with
// impostor_options::metallic_roughness, its front face metallic 0.5, roughness 0.6 and
// normal-mapped (a constant texel tilting the normal), seen straight from the front under the
// default sun. The face's centre must be the BRDF of what the atlases hold there: the base
// colour, the mapped normal and the surface, each stored in 8 bits.
const glm::dvec3 impostor_tilt = glm::normalize(glm::dvec3(200, 160, 220) / 255.0 * 2.0 - 1.0);

result<image_rgba8> draw_pbr_impostor(scene_kit& k) {
    mesh_data box = pacemark::make_shaded_box();
    for (material_data& md : box.materials) md.metallic_roughness = true;
    material_data& front = box.materials[1];  // +Z
    front.metallic = 0.5f, front.roughness = 0.6f;
    front.normal_image = solid_image({200, 160, 220, 255}, {200, 160, 220, 255});
    auto atlas = impostor_atlas::bake(k.get_backend(), box, {.views = 8, .tile_width = 64, .tile_height = 64, .metallic_roughness = true});
    if (!atlas) return atlas.err();
    return draw_impostor_view(k, *atlas, atlas->parameters(pbr_lighting{}), 0.0f);
}

std::vector<probe> pbr_impostor_probes() {
    // What the atlases hold, 8 bits each: the base colour (linear), the mapped normal, the surface.
    auto q = [](double x) { return std::round(std::clamp(x, 0.0, 1.0) * 255.0) / 255.0; };
    const glm::vec4 c = pacemark::face_color(1);
    const surface sf{.base = {q(c.r), q(c.g), q(c.b)}, .metallic = q(0.5), .roughness = q(0.6)};
    const dvec3 stored = glm::dvec3(q(impostor_tilt.x * 0.5 + 0.5), q(impostor_tilt.y * 0.5 + 0.5), q(impostor_tilt.z * 0.5 + 0.5));
    const dvec3 n = glm::normalize(stored * 2.0 - 1.0);
    return {{32, 32, shade(sf, n, {0, 0, 1}, pbr_lighting{}), 2, "the front face's centre: metallic 0.5, roughness 0.6, normal-mapped"}};
}

}  // namespace

void add_pbr_scenes(std::vector<conformance_scene>& out) {
    out.push_back({
        .name = "metal_rough_spheres",
        .what = "metallic-roughness: 5 x 5 spheres, metallic 0..1 across, roughness 0..1 up (the glTF BRDF), lit from the front and (above) from behind",
        .kind = scene_kind::shaded,
        .width = 160,
        .height = 320,
        .probes = sphere_probes(),
        .draw = draw_metal_rough_spheres,
    });
    out.push_back({
        .name = "morph_targets",
        .what = "morph targets (skinned_pbr): a target lifting a quad's top edge, weights 0, 0.5 and 0.9 in one instanced draw",
        .kind = scene_kind::shaded,
        .width = 96,
        .height = 64,
        .probes = morph_probes(),
        .instance_sets = true,
        .draw = draw_morph_targets,
    });
    out.push_back({
        .name = "impostor_pbr",
        .what = "a metallic-roughness impostor: the box baked for impostor_pbr (base colour, mapped normals, metallic-roughness-occlusion), from the front",
        .kind = scene_kind::shaded,
        .probes = pbr_impostor_probes(),
        .draw = draw_pbr_impostor,
    });
    out.push_back({
        .name = "pbr_maps",
        .what = "metallic-roughness maps: normal, occlusion, emissive and metallic-roughness textures; alpha mask and blend; double-sided; Fresnel at a grazing sun",
        .kind = scene_kind::shaded,
        .width = 192,
        .height = 96,
        .probes = map_probes(),
        .draw = draw_pbr_maps,
    });
}

}  // namespace pace::conformance
