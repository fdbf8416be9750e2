#include "scene_kit.hpp"

#include <algorithm>
#include <cmath>

#include "pace/device/pass_constants.hpp"

namespace pace::test {

template <class T>
T scene_kit::check(result<T> r) {
    if (r.ok()) return *r;
    fail(r.err());
    return T{};
}

void scene_kit::fail(const error& e) {
    if (!failed_) first_error_ = e;
    failed_ = true;
}

pipeline_handle scene_kit::pipeline(const std::string& program, bool textured, cull_mode cull, bool depth,
                                    blend_mode blend) {
    vertex_format f;
    f.attributes.push_back({vertex_semantic::position, vertex_type::float3, 0, 0});
    if (textured) f.attributes.push_back({vertex_semantic::uv, vertex_type::float2, 12, 0});
    f.strides[0] = sizeof(quad_vertex);
    return pipeline({.name = "conformance." + program, .program = program, .format = f, .cull = cull,
                     .depth_test = depth, .depth_write = depth, .blend = blend});
}

pipeline_handle scene_kit::pipeline(const pipeline_desc& desc) { return check(b_.create_pipeline(desc)); }

parameter_block_handle scene_kit::color(glm::vec4 rgba, std::vector<texture_binding> textures) {
    return constants(std::as_bytes(std::span(&rgba, 1)), std::move(textures));
}

parameter_block_handle scene_kit::constants(std::span<const std::byte> bytes, std::vector<texture_binding> textures) {
    parameter_block_desc d{.name = "conformance.material"};
    d.constants.assign(bytes.begin(), bytes.end());
    d.textures = std::move(textures);
    return check(b_.create_parameter_block(d));
}

buffer_handle scene_kit::buffer(buffer_kind kind, std::span<const std::byte> bytes, const std::string& name) {
    return check(b_.create_buffer({.name = name, .kind = kind, .initial_data = bytes}));
}

buffer_handle scene_kit::quad(float x0, float y0, float x1, float y1, float z) {
    const quad_vertex v[4] = {{{x0, y0, z}, {0, 0}}, {{x1, y0, z}, {1, 0}}, {{x1, y1, z}, {1, 1}}, {{x0, y1, z}, {0, 1}}};
    return buffer(buffer_kind::vertex, std::as_bytes(std::span(v)), "conformance.quad");
}

buffer_handle scene_kit::triangle(glm::vec2 a, glm::vec2 bb, glm::vec2 c, float z) {
    const quad_vertex v[4] = {{{a, z}, {0, 0}}, {{bb, z}, {1, 0}}, {{c, z}, {1, 1}}, {{c, z}, {1, 1}}};
    return buffer(buffer_kind::vertex, std::as_bytes(std::span(v)), "conformance.triangle");
}

texture_handle scene_kit::texture(std::uint32_t w, std::uint32_t h, std::span<const std::uint8_t> texels, bool mipmaps) {
    return check(b_.create_texture({.name = "conformance.texture", .width = w, .height = h,
                                    .generate_mipmaps = mipmaps, .pixels = std::as_bytes(texels)}));
}

texture_handle scene_kit::checker(bool mipmaps) {
    static const std::uint8_t texels[16] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
    return texture(2, 2, texels, mipmaps);
}

render_target_handle scene_kit::target(const render_target_desc& desc) { return check(b_.create_render_target(desc)); }

void scene_kit::begin(command_stream& s, render_target_handle target, glm::vec4 clear, std::uint32_t clear_flags,
                      std::uint32_t w, std::uint32_t h) {
    w = w ? w : width_;
    h = h ? h : height_;
    s.begin_pass({.target = target, .clear_flags = clear_flags, .clear_color = clear, .clear_depth = 1.0f,
                  .label = s.add_text("conformance pass")});
    s.set_viewport({.x = 0, .y = 0, .width = std::int32_t(w), .height = std::int32_t(h)});
    set_camera(s, glm::orthoRH_ZO(-1.0f, 1.0f, -1.0f, 1.0f, 0.0f, 10.0f), w, h);
}

void scene_kit::set_camera(command_stream& s, const glm::mat4& projection, std::uint32_t w, std::uint32_t h) {
    pass_constants pc;
    pc.view_projection = pc.projection = projection;
    pc.viewport = {0, 0, w ? w : width_, h ? h : height_};
    s.set_pass_constants({.data = s.add_data(std::as_bytes(std::span(&pc, 1)))});
}

buffer_handle scene_kit::identity_instance() {
    if (!identity_.valid()) {
        const instance_record identity = make_instance_record(glm::mat4(1.0f));
        identity_ = check(b_.create_buffer({.name = "conformance.instance", .kind = buffer_kind::instance,
                                            .usage = buffer_usage::static_write_only,
                                            .initial_data = std::as_bytes(std::span(&identity, 1))}));
    }
    return identity_;
}

buffer_handle scene_kit::quad_indices() {
    if (!indices_.valid()) {
        const std::uint32_t i[6] = {0, 1, 2, 0, 2, 3};
        indices_ = buffer(buffer_kind::index, std::as_bytes(std::span(i)), "conformance.indices");
    }
    return indices_;
}

void scene_kit::draw(command_stream& s, pipeline_handle p, parameter_block_handle params, buffer_handle vertices,
                     std::uint32_t index_count) {
    s.bind_pipeline({.pipeline = p});
    s.bind_parameters({.parameters = params});
    s.bind_vertex_buffer({.stream = 0, .buffer = vertices});
    s.bind_index_buffer({.buffer = quad_indices(), .format = std::uint32_t(index_type::u32)});
    s.bind_instances({.buffer = identity_instance()});
    s.draw_indexed({.index_count = index_count, .instance_count = 1});
}

result<image_rgba8> scene_kit::run(const command_stream& s, render_target_handle target) {
    if (failed_) return first_error_;
    if (status st = b_.execute(s); !st) return st.err();
    return read(target);
}

result<image_rgba8> scene_kit::read(render_target_handle target) {
    if (failed_) return first_error_;
    if (status st = b_.finish(); !st) return st.err();
    return b_.read_pixels(target);
}

rgba8 to_rgba8(glm::vec4 c) {
    auto u = [](float v) { return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
    return {u(c.r), u(c.g), u(c.b), u(c.a)};
}

glm::vec4 bilinear_checker(glm::vec2 uv) {
    const glm::vec4 t[2][2] = {{{1, 0, 0, 1}, {0, 1, 0, 1}}, {{0, 0, 1, 1}, {1, 1, 1, 1}}};  // [row][column]
    const glm::vec2 p = uv * 2.0f - 0.5f;
    const glm::vec2 f = p - glm::floor(p);
    auto at = [&](int x, int y) { return t[std::clamp(y, 0, 1)][std::clamp(x, 0, 1)]; };
    const int x0 = int(std::floor(p.x)), y0 = int(std::floor(p.y));
    return glm::mix(glm::mix(at(x0, y0), at(x0 + 1, y0), f.x), glm::mix(at(x0, y0 + 1), at(x0 + 1, y0 + 1), f.x), f.y);
}

}  // namespace pace::test
