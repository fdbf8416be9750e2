#include <array>
#include <cstring>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "pace/capture/capture.hpp"

#include "pace/base/budget.hpp"
#include "pace/device/memory_ledger.hpp"
#include "pace/device/render_target.hpp"
#include "pace/stream/command_io.hpp"
#include "pace/config/json_lines.hpp"
#include "pace/base/file_io.hpp"

namespace pace::capture {

namespace {

using json = nlohmann::ordered_json;

// The manifest names every enumeration by its value's name: readable, and a value outside the
// list is an error instead of a cast.
constexpr std::array buffer_kinds{"vertex", "index", "instance", "uniform", "storage"};
constexpr std::array buffer_usages{"static", "dynamic", "static_write_only", "dynamic_write_only", "dynamic_discardable",
                                 "mapped"};
constexpr std::array texture_formats{"rgba8", "srgb8_alpha8", "depth32f", "rgba16f", "rgba32f", "r32f", "r32ui",
                                     "depth24_stencil8"};
constexpr std::array texture_filters{"nearest", "linear", "linear_mipmap"};
constexpr std::array semantics{"position", "normal", "uv", "color", "joints", "weights"};
constexpr std::array vertex_types{"float2", "float3", "float4", "unorm8x4", "uint16x4", "uint1"};
constexpr std::array primitives{"triangles", "lines"};
constexpr std::array cull_modes{"none", "back", "front"};
constexpr std::array compare_ops{"never", "less", "less_equal", "equal", "greater", "always"};
constexpr std::array blend_modes{"opaque", "alpha", "additive"};

template <class E, std::size_t N>
std::string name_of(const std::array<const char*, N>& names, E value) {
    const auto i = static_cast<std::size_t>(value);
    return i < N ? names[i] : "unknown";
}

json handle_json(captured_handle h) { return json::array({h.index, h.generation}); }

// --- writing -------------------------------------------------------------------------------

class writer {
public:
    json range(std::span<const std::byte> bytes) {
        const std::size_t at = data.size();
        data.insert(data.end(), bytes.begin(), bytes.end());
        return json::array({at, bytes.size()});
    }

    json describe(const resource& r) {
        json j{{"kind", kind_name(r.desc)}, {"handle", handle_json(r.handle)}};
        std::visit([&](const auto& d) { add(j, d); }, r.desc);
        return j;
    }

    std::vector<std::byte> data;

private:
    void add(json& j, const buffer_record& b) {
        j["name"] = b.name;
        j["buffer_kind"] = name_of(buffer_kinds, b.kind);
        j["usage"] = name_of(buffer_usages, b.usage);
        j["data"] = range(b.bytes);
    }
    void add(json& j, const texture_record& t) {
        j["name"] = t.name;
        j["width"] = t.width;
        j["height"] = t.height;
        j["format"] = name_of(texture_formats, t.format);
        j["mipmaps"] = t.generate_mipmaps;
        j["data"] = range(t.pixels);
    }
    void add(json& j, const compute_pipeline_desc& p) {
        j["name"] = p.name;
        j["program"] = p.program;
    }
    void add(json& j, const pipeline_desc& p) {
        j["name"] = p.name;
        j["program"] = p.program;
        json attributes = json::array();
        for (const vertex_attribute& a : p.format.attributes)
            attributes.push_back(json::array({name_of(semantics, a.semantic), name_of(vertex_types, a.type), a.offset, a.stream}));
        j["attributes"] = std::move(attributes);
        j["strides"] = p.format.strides;
        j["primitive"] = name_of(primitives, p.primitive);
        j["cull"] = name_of(cull_modes, p.cull);
        j["depth_test"] = p.depth_test;
        j["depth_write"] = p.depth_write;
        j["depth_compare"] = name_of(compare_ops, p.depth_compare);
        j["blend"] = name_of(blend_modes, p.blend);
        j["color_format"] = name_of(texture_formats, p.color_format);
        j["has_depth"] = p.has_depth;
    }
    void add(json& j, const parameter_block_record& p) {
        j["name"] = p.name;
        j["constants"] = range(p.constants);
        json textures = json::array();
        for (const parameter_texture& t : p.textures)
            textures.push_back(json::array({handle_json(t.texture), name_of(texture_filters, t.sampler.filter), t.sampler.repeat}));
        j["textures"] = std::move(textures);
    }
    void add(json& j, const render_target_desc& t) {
        j["name"] = t.name;
        j["width"] = t.width;
        j["height"] = t.height;
        j["color_format"] = name_of(texture_formats, t.color_format);
        j["has_color"] = t.has_color;
        j["has_depth"] = t.has_depth;
        j["depth_format"] = name_of(texture_formats, t.depth_format);
        j["samples"] = t.samples;
    }
    void add(json& j, const target_texture_record& t) {
        j["target"] = handle_json(t.target);
        j["depth"] = t.depth;
    }
};

status write_bytes(const std::filesystem::path& path, std::span<const std::byte> bytes) {
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    if (!f) return make_error(log_code::io_error, path.string() + ": cannot open for writing");
    f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
    f.close();
    if (!f) return make_error(log_code::io_error, path.string() + ": write failed");
    return {};
}

// --- reading -------------------------------------------------------------------------------

// One resource's fields, read with its place in every error.
class field_reader {
public:
    field_reader(const json& j, std::string where, std::span<const std::byte> data)
        : j_(j), where_(std::move(where)), data_(data) {}

    error fail(const std::string& what) const { return {log_code::capture_format, where_ + ": " + what}; }

    bool has(const char* key) const { return j_.contains(key); }
    result<const json*> field(const char* key) const {
        auto it = j_.find(key);
        if (it == j_.end()) return fail(std::string("missing '") + key + "'");
        return &*it;
    }

    result<std::string> text(const char* key) const {
        auto f = field(key);
        if (!f) return f.err();
        if (!(*f)->is_string()) return fail(std::string("'") + key + "' must be a string");
        return (*f)->get<std::string>();
    }

    result<bool> flag(const char* key) const {
        auto f = field(key);
        if (!f) return f.err();
        if (!(*f)->is_boolean()) return fail(std::string("'") + key + "' must be true or false");
        return (*f)->get<bool>();
    }

    result<std::uint32_t> number(const json& v, const std::string& what, std::uint64_t max = 0xffffffffu) const {
        if (!v.is_number_unsigned() || v.get<std::uint64_t>() > max)
            return fail(what + " must be a whole number from 0 to " + std::to_string(max));
        return std::uint32_t(v.get<std::uint64_t>());
    }
    result<std::uint32_t> number(const char* key, std::uint64_t max = 0xffffffffu) const {
        auto f = field(key);
        if (!f) return f.err();
        return number(**f, std::string("'") + key + "'", max);
    }

    template <std::size_t N>
    result<std::size_t> name(const json& v, const std::array<const char*, N>& names, const std::string& what) const {
        if (v.is_string())
            for (std::size_t i = 0; i < N; ++i)
                if (v.get<std::string>() == names[i]) return i;
        std::string list;
        for (const char* n : names) list += (list.empty() ? "" : ", ") + std::string(n);
        return fail(what + " must be one of " + list + ", got " + v.dump());
    }
    template <class E, std::size_t N>
    status choice(const char* key, const std::array<const char*, N>& names, E& out) const {
        auto f = field(key);
        if (!f) return f.err();
        auto i = name(**f, names, std::string("'") + key + "'");
        if (!i) return i.err();
        out = static_cast<E>(*i);
        return {};
    }

    result<captured_handle> handle(const json& v, const std::string& what) const {
        if (!v.is_array() || v.size() != 2 || !v[0].is_number_unsigned() || !v[1].is_number_unsigned() ||
            v[0].get<std::uint64_t>() > 0xffffffffu || v[1].get<std::uint64_t>() > 0xffffffffu || v[1].get<std::uint64_t>() == 0)
            return fail(what + " must be [index, generation] with a generation from 1, got " + v.dump());
        return captured_handle{std::uint32_t(v[0].get<std::uint64_t>()), std::uint32_t(v[1].get<std::uint64_t>())};
    }

    // [offset, size] inside data.bin.
    result<std::vector<std::byte>> bytes(const char* key) const {
        auto f = field(key);
        if (!f) return f.err();
        const json& v = **f;
        if (!v.is_array() || v.size() != 2 || !v[0].is_number_unsigned() || !v[1].is_number_unsigned())
            return fail(std::string("'") + key + "' must be [offset, size]");
        const std::uint64_t at = v[0].get<std::uint64_t>(), n = v[1].get<std::uint64_t>();
        if (at > data_.size() || n > data_.size() - at)
            return error{log_code::capture_data_range, where_ + ": '" + key + "' [" + std::to_string(at) + ", " +
                                                           std::to_string(n) + "] lies outside data.bin (" +
                                                           std::to_string(data_.size()) + " bytes)"};
        return std::vector<std::byte>(data_.begin() + std::ptrdiff_t(at), data_.begin() + std::ptrdiff_t(at + n));
    }

private:
    const json& j_;
    std::string where_;
    std::span<const std::byte> data_;
};

#define PACE_TRY(var, expr)           \
    auto var##_r = (expr);            \
    if (!var##_r) return var##_r.err(); \
    auto var = std::move(*var##_r)
#define PACE_TRY_STATUS(expr) \
    if (status s_ = (expr); !s_) return s_.err()

result<resource_desc> read_buffer(const field_reader& f) {
    buffer_record b;
    PACE_TRY(name, f.text("name"));
    b.name = std::move(name);
    PACE_TRY_STATUS(f.choice("buffer_kind", buffer_kinds, b.kind));
    PACE_TRY_STATUS(f.choice("usage", buffer_usages, b.usage));
    PACE_TRY(bytes, f.bytes("data"));
    if (bytes.empty()) return f.fail("a buffer holds at least one byte");
    b.bytes = std::move(bytes);
    return resource_desc(std::move(b));
}

// The name and size a texture and a render target both have.
status read_named_size(const field_reader& f, std::string& name, std::uint32_t& width, std::uint32_t& height) {
    PACE_TRY(n, f.text("name"));
    PACE_TRY(w, f.number("width"));
    PACE_TRY(h, f.number("height"));
    name = std::move(n), width = w, height = h;
    return {};
}

result<resource_desc> read_texture(const field_reader& f) {
    texture_record t;
    PACE_TRY_STATUS(read_named_size(f, t.name, t.width, t.height));
    PACE_TRY_STATUS(f.choice("format", texture_formats, t.format));
    PACE_TRY(mipmaps, f.flag("mipmaps"));
    t.generate_mipmaps = mipmaps;
    PACE_TRY(pixels, f.bytes("data"));
    t.pixels = std::move(pixels);
    return resource_desc(std::move(t));
}

result<resource_desc> read_compute_pipeline(const field_reader& f) {
    compute_pipeline_desc p;
    PACE_TRY(name, f.text("name"));
    PACE_TRY(program, f.text("program"));
    p.name = std::move(name), p.program = std::move(program);
    return resource_desc(std::move(p));
}

result<resource_desc> read_pipeline(const field_reader& f) {
    pipeline_desc p;
    PACE_TRY(name, f.text("name"));
    PACE_TRY(program, f.text("program"));
    p.name = std::move(name), p.program = std::move(program);
    PACE_TRY(attributes, f.field("attributes"));
    if (!attributes->is_array() || attributes->size() > 16) return f.fail("'attributes' must be a list of at most 16");
    for (const json& a : *attributes) {
        if (!a.is_array() || a.size() != 4) return f.fail("an attribute must be [semantic, type, offset, stream]");
        PACE_TRY(semantic, f.name(a[0], semantics, "an attribute's semantic"));
        PACE_TRY(type, f.name(a[1], vertex_types, "an attribute's type"));
        PACE_TRY(offset, f.number(a[2], "an attribute's offset", 1u << 16));
        PACE_TRY(stream, f.number(a[3], "an attribute's stream", vertex_format::max_streams - 1));
        p.format.attributes.push_back({static_cast<vertex_semantic>(semantic), static_cast<vertex_type>(type), offset, stream});
    }
    PACE_TRY(strides, f.field("strides"));
    if (!strides->is_array() || strides->size() != vertex_format::max_streams)
        return f.fail("'strides' must list " + std::to_string(vertex_format::max_streams) + " strides");
    for (std::size_t i = 0; i < vertex_format::max_streams; ++i) {
        PACE_TRY(stride, f.number((*strides)[i], "a stride", 1u << 16));
        p.format.strides[i] = stride;
    }
    PACE_TRY_STATUS(f.choice("primitive", primitives, p.primitive));
    PACE_TRY_STATUS(f.choice("cull", cull_modes, p.cull));
    PACE_TRY(depth_test, f.flag("depth_test"));
    PACE_TRY(depth_write, f.flag("depth_write"));
    PACE_TRY(has_depth, f.flag("has_depth"));
    p.depth_test = depth_test, p.depth_write = depth_write, p.has_depth = has_depth;
    PACE_TRY_STATUS(f.choice("depth_compare", compare_ops, p.depth_compare));
    PACE_TRY_STATUS(f.choice("blend", blend_modes, p.blend));
    PACE_TRY_STATUS(f.choice("color_format", texture_formats, p.color_format));
    return resource_desc(std::move(p));
}

result<resource_desc> read_parameter_block(const field_reader& f) {
    parameter_block_record p;
    PACE_TRY(name, f.text("name"));
    p.name = std::move(name);
    PACE_TRY(constants, f.bytes("constants"));
    if (constants.size() > parameter_block_desc::max_constants)
        return f.fail("'constants' holds " + std::to_string(constants.size()) + " bytes; the most is " +
                      std::to_string(parameter_block_desc::max_constants));
    p.constants = std::move(constants);
    PACE_TRY(textures, f.field("textures"));
    if (!textures->is_array() || textures->size() > parameter_block_desc::max_textures)
        return f.fail("'textures' must be a list of at most " + std::to_string(parameter_block_desc::max_textures));
    for (const json& t : *textures) {
        if (!t.is_array() || t.size() != 3 || !t[2].is_boolean())
            return f.fail("a texture binding must be [[index, generation], filter, repeat]");
        PACE_TRY(h, f.handle(t[0], "a texture binding's texture"));
        PACE_TRY(filter, f.name(t[1], texture_filters, "a texture binding's filter"));
        p.textures.push_back({h, {static_cast<texture_filter>(filter), t[2].get<bool>()}});
    }
    return resource_desc(std::move(p));
}

result<resource_desc> read_render_target(const field_reader& f) {
    render_target_desc t;
    PACE_TRY_STATUS(read_named_size(f, t.name, t.width, t.height));
    PACE_TRY_STATUS(f.choice("color_format", texture_formats, t.color_format));
    PACE_TRY(has_color, f.flag("has_color"));
    PACE_TRY(has_depth, f.flag("has_depth"));
    t.has_color = has_color, t.has_depth = has_depth;
    // Captures made before targets had a depth format and samples: depth32f, one sample.
    if (f.has("depth_format")) {
        PACE_TRY_STATUS(f.choice("depth_format", texture_formats, t.depth_format));
    }
    if (f.has("samples")) {
        PACE_TRY(samples, f.number("samples", 4));
        t.samples = samples;
    }
    if (status s = check_attachments(t); !s) return f.fail(s.err().message);
    return resource_desc(std::move(t));
}

result<resource_desc> read_target_texture(const field_reader& f) {
    PACE_TRY(target, f.field("target"));
    PACE_TRY(h, f.handle(*target, "'target'"));
    PACE_TRY(depth, f.flag("depth"));
    return resource_desc(target_texture_record{h, depth});
}

// Each reference names an earlier resource of the right kind.
status check_references(const std::vector<resource>& resources, std::string_view name) {
    std::map<std::tuple<int, std::uint32_t, std::uint32_t>, std::size_t> seen;
    for (std::size_t i = 0; i < resources.size(); ++i) {
        const resource& r = resources[i];
        const std::string where = std::string(name) + ": resource " + std::to_string(i) + " (" + std::string(kind_name(r.desc)) + ")";
        auto earlier = [&](int pool, captured_handle h) { return seen.count({pool, h.index, h.generation}) > 0; };
        if (const auto* p = std::get_if<parameter_block_record>(&r.desc))
            for (const parameter_texture& t : p->textures)
                if (!earlier(texture_pool, t.texture))
                    return make_error(log_code::capture_reference, where + ": texture [" + std::to_string(t.texture.index) + ", " +
                                                                       std::to_string(t.texture.generation) +
                                                                       "] is not an earlier texture");
        if (const auto* t = std::get_if<target_texture_record>(&r.desc))
            if (!earlier(render_target_pool, t->target))
                return make_error(log_code::capture_reference, where + ": target [" + std::to_string(t->target.index) + ", " +
                                                                   std::to_string(t->target.generation) +
                                                                   "] is not an earlier render target");
        if (!seen.emplace(std::make_tuple(int(pool_of(r.desc)), r.handle.index, r.handle.generation), i).second)
            return make_error(log_code::capture_reference, where + ": handle [" + std::to_string(r.handle.index) + ", " +
                                                               std::to_string(r.handle.generation) + "] is taken twice");
    }
    return {};
}

}  // namespace

std::string_view kind_name(const resource_desc& d) {
    constexpr std::array<const char*, std::variant_size_v<resource_desc>> names{
        "buffer", "texture", "pipeline", "parameter_block", "render_target", "target_texture", "compute_pipeline"};
    return names[d.index()];
}

status save(const frame_capture& c, const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) return make_error(log_code::io_error, dir.string() + ": cannot make the folder: " + ec.message());
    // One resource a line: a manifest of thousands stays readable and diffable.
    writer w;
    const json head{{"pace_capture", 1}, {"width", c.width}, {"height", c.height}, {"backend", c.backend}, {"device", c.device}};
    std::string text = head.dump();
    text.pop_back();  // the closing brace: the resources follow
    text += ",\n\"resources\": [";
    for (std::size_t i = 0; i < c.resources.size(); ++i) text += (i ? ",\n  " : "\n  ") + w.describe(c.resources[i]).dump();
    text += "\n]}\n";
    if (status s = write_bytes(dir / "capture.json", std::as_bytes(std::span(text))); !s) return s;
    if (status s = write_bytes(dir / "data.bin", w.data); !s) return s;
    return save_stream(c.stream, dir / "frame.pace");
}

// What replaying the capture makes on a backend (its default target, every buffer, texture and
// target), charged against the memory budget before any of it is made: a manifest's sizes are
// only numbers until a backend allocates them.
static status charge_replay(const frame_capture& c, const std::string& name) {
    memory_account budget(name + " (replayed)");
    const extent2d frame{c.width, c.height};
    if (status s = budget.charge(target_bytes({.width = c.width, .height = c.height}, frame).total(),
                                 "its frame (" + std::to_string(c.width) + "x" + std::to_string(c.height) + ")");
        !s)
        return s;
    for (std::size_t i = 0; i < c.resources.size(); ++i) {
        const std::string what = "resource " + std::to_string(i) + " (" + std::string(kind_name(c.resources[i].desc)) + ")";
        const std::uint64_t bytes = std::visit(
            [&](const auto& d) -> std::uint64_t {
                using D = std::remove_cvref_t<decltype(d)>;
                if constexpr (std::is_same_v<D, buffer_record>) return d.bytes.size();
                else if constexpr (std::is_same_v<D, texture_record>) return texture_bytes(d.width, d.height, d.format, d.generate_mipmaps);
                else if constexpr (std::is_same_v<D, render_target_desc>) return target_bytes(d, target_extent(d, frame)).total();
                else return 0;
            },
            c.resources[i].desc);
        if (status s = budget.charge(bytes, what); !s) return s;
    }
    return {};
}

result<frame_capture> load(const std::filesystem::path& dir) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        return make_error(log_code::file_not_found, dir.string() + ": not a capture folder (no such folder)");
    // Loading holds the files and a copy of the data in its records, and the manifest's DOM
    // (about 20 bytes of nlohmann values a byte of compact JSON at worst): charged first.
    memory_account budget(dir.string() + " (loaded)");
    std::uint64_t bytes = 0;
    for (auto [file, factor] : {std::pair{"capture.json", 20}, {"data.bin", 2}, {"frame.pace", 2}})
        if (std::error_code size_ec; std::filesystem::is_regular_file(dir / file, size_ec))
            bytes = saturating_add(bytes, saturating_mul(std::filesystem::file_size(dir / file, size_ec), std::uint64_t(factor)));
    if (status s = budget.charge(bytes, "its files read"); !s) return s.err();
    auto manifest = read_file(dir / "capture.json", max_manifest_bytes, "capture manifest");
    if (!manifest) return manifest.err();
    auto data = read_file(dir / "data.bin", max_data_bytes, "capture data");
    if (!data) return data.err();
    auto stream = read_file(dir / "frame.pace", max_stream_file_bytes, "capture stream");
    if (!stream) return stream.err();
    return parse(*manifest, std::as_bytes(std::span(*data)), std::as_bytes(std::span(*stream)), dir.string());
}

result<frame_capture> parse(std::string_view manifest, std::span<const std::byte> data,
                            std::span<const std::byte> stream, std::string_view name) {
    const std::string where = std::string(name) + "/capture.json";
    if (manifest.size() > max_manifest_bytes)
        return make_error(log_code::input_too_large, where + ": over " + std::to_string(max_manifest_bytes >> 20) + " MiB");
    if (auto at = config::first_too_deep(manifest, max_manifest_depth))
        return make_error(log_code::nesting_too_deep, where + ":" + std::to_string(config::line_of(manifest, *at)) +
                                                          ": nested deeper than " + std::to_string(max_manifest_depth));
    const json j = json::parse(manifest, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return make_error(log_code::capture_format, where + ": not a JSON object");
    const field_reader top(j, where, data);
    auto version = top.number("pace_capture");
    if (!version) return version.err();
    if (*version != 1)
        return make_error(log_code::capture_format, where + ": capture format " + std::to_string(*version) + "; this reads 1");
    frame_capture c;
    PACE_TRY(width, top.number("width", 16384));
    PACE_TRY(height, top.number("height", 16384));
    if (width == 0 || height == 0) return top.fail("the frame's size must not be 0");
    c.width = width, c.height = height;
    PACE_TRY(backend, top.text("backend"));
    PACE_TRY(device, top.text("device"));
    c.backend = std::move(backend), c.device = std::move(device);
    PACE_TRY(resources, top.field("resources"));
    if (!resources->is_array()) return top.fail("'resources' must be a list");
    if (resources->size() > max_resources)
        return make_error(log_code::input_too_large, where + ": " + std::to_string(resources->size()) +
                                                         " resources; the most is " + std::to_string(max_resources));
    for (std::size_t i = 0; i < resources->size(); ++i) {
        const json& r = (*resources)[i];
        const std::string at = where + ": resource " + std::to_string(i);
        if (!r.is_object()) return make_error(log_code::capture_format, at + ": not an object");
        const field_reader f(r, at, data);
        PACE_TRY(kind, f.text("kind"));
        PACE_TRY(handle_json_value, f.field("handle"));
        PACE_TRY(handle, f.handle(*handle_json_value, "'handle'"));
        result<resource_desc> desc = kind == "buffer"            ? read_buffer(f)
                                     : kind == "texture"         ? read_texture(f)
                                     : kind == "pipeline"        ? read_pipeline(f)
                                     : kind == "parameter_block" ? read_parameter_block(f)
                                     : kind == "render_target"   ? read_render_target(f)
                                     : kind == "target_texture"  ? read_target_texture(f)
                                     : kind == "compute_pipeline" ? read_compute_pipeline(f)
                                                                 : result<resource_desc>(f.fail("unknown kind '" + kind + "'"));
        if (!desc) return desc.err();
        c.resources.push_back({handle, std::move(*desc)});
    }
    if (status s = check_references(c.resources, where); !s) return s.err();
    auto frame = load_stream_bytes(stream, std::string(name) + "/frame.pace");
    if (!frame) return frame.err();
    c.stream = std::move(*frame);
    if (const std::uint32_t passes = c.stream.counts().of(command_type::begin_pass); passes > max_passes)
        return make_error(log_code::input_too_large, std::string(name) + "/frame.pace: " + std::to_string(passes) +
                                                         " passes in the frame; the most is " + std::to_string(max_passes));
    if (status s = charge_replay(c, std::string(name)); !s) return s.err();
    return c;
}

}  // namespace pace::capture
