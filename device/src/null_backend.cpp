#include "pace/device/null_backend.hpp"

#include <sys/mman.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "pace/device/handle_error.hpp"
#include "pace/device/memory_ledger.hpp"

namespace pace {

namespace {

// Host memory for a mapped buffer, in huge pages where the kernel gives them (as drivers place
// large mappings): the first touch of a page costs one fault per 2 MiB, not per 4 KiB.
struct host_memory_free {
    void operator()(std::byte* p) const { std::free(p); }
};
using host_memory = std::unique_ptr<std::byte[], host_memory_free>;

host_memory allocate_host(std::size_t size) {
    constexpr std::size_t huge = std::size_t(1) << 21;
    const std::size_t rounded = (size + huge - 1) / huge * huge;
    auto* p = static_cast<std::byte*>(std::aligned_alloc(huge, rounded));
    if (p) (void)madvise(p, rounded, MADV_HUGEPAGE);  // a hint: without it, plain pages
    return host_memory(p);
}

struct buffer_record {
    std::uint64_t size;
    buffer_usage usage;
    std::string name;
    // Mapped buffers only: the memory map_buffer hands out. Not zeroed (as a device's is not), so
    // its pages are only touched where the application writes.
    host_memory bytes;
    std::uint64_t charged = 0;  // what the ledger holds for it
};
struct render_target_record {
    std::uint32_t width, height;
    float scale;                  // above 0: follows the default target
    texture_handle color, depth;  // either may be absent
};

class null_backend final : public backend {
public:
    explicit null_backend(const backend_options& o) : options_(o), size_{o.width, o.height}, ledger_("null", o) {}

    std::string_view name() const override { return "null"; }
    device_info device() const override { return {"null device", "no rasterizer"}; }
    std::uint32_t frame_latency() const override { return 0; }  // nothing reads a frame after it executes

    // Every call of the backend API (backend_api.inc), declared from the list; defined below.
    PACE_BACKEND_OVERRIDES
private:
    template <class Pool, class H>
    status erase(Pool& pool, H h, const char* what) {
        if (!pool.erase(h)) return not_live(pool.state(h), "destroy", what, h);
        return {};
    }
    // A texture of a target, charged as a device would hold it (the null device charges what the
    // others would, so a description over the budget is refused on every backend alike).
    result<texture_handle> target_part(const render_target_desc& d, extent2d e, std::uint64_t bytes, texture_format f, const char* part);
    void free_texture(texture_handle h) {
        if (const std::uint64_t* bytes = textures_.get(h)) ledger_.free(*bytes);
        textures_.erase(h);
    }

    backend_options options_;
    extent2d size_;
    handle_pool<buffer_record, buffer_tag> buffers_;
    handle_pool<std::uint64_t, texture_tag> textures_;  // the bytes charged for each
    handle_pool<vertex_format, pipeline_tag> pipelines_;
    handle_pool<int, parameter_block_tag> parameters_;
    handle_pool<render_target_record, render_target_tag> targets_;
    backend_counters counters_;
    memory_ledger ledger_;
    status run(const command_stream& stream);
};

result<buffer_handle> null_backend::create_buffer(const buffer_desc& d) {
    auto size = checked_size(d);
    if (!size) return size.err();
    if (status s = ledger_.allocate(*size, "buffer '" + d.name + "' (" + format_bytes(*size) + ")"); !s) return s.err();
    buffer_record r{*size, d.usage, d.name, {}, *size};
    if (d.usage == buffer_usage::mapped) {
        r.bytes = allocate_host(std::size_t(*size));
        if (!r.bytes) {
            ledger_.free(*size);
            return make_error(log_code::device_creation_failed, "buffer '" + d.name + "': no memory for " + std::to_string(*size) + " bytes");
        }
        std::copy(d.initial_data.begin(), d.initial_data.end(), r.bytes.get());
    }
    return buffers_.insert(std::move(r));
}

result<texture_handle> null_backend::create_texture(const texture_desc& d) {
    const std::uint64_t bytes = texture_bytes(d.width, d.height, d.format, d.generate_mipmaps);
    if (status s = ledger_.allocate(bytes, "texture '" + d.name + "' (" + std::to_string(d.width) + "x" + std::to_string(d.height) +
                                               " " + std::string(to_string(d.format)) + ")");
        !s)
        return s.err();
    return textures_.insert(bytes);
}

result<texture_handle> null_backend::target_part(const render_target_desc& d, extent2d e, std::uint64_t bytes, texture_format f,
                                                 const char* part) {
    if (status s = ledger_.allocate(bytes, "render target '" + d.name + "' " + part + " (" + std::to_string(e.width) + "x" +
                                               std::to_string(e.height) + " " + std::string(to_string(f)) + ", " +
                                               std::to_string(d.samples) + " samples)");
        !s)
        return s.err();
    return textures_.insert(bytes);
}
result<pipeline_handle> null_backend::create_pipeline(const pipeline_desc& d) {
    if (d.program.empty()) return make_error(log_code::invalid_argument, "pipeline '" + d.name + "': no program");
    if (status s = check_vertex_format(d.format, d.name); !s) return s.err();
    return pipelines_.insert(d.format);
}

result<pipeline_handle> null_backend::create_compute_pipeline(const compute_pipeline_desc& d) {
    if (d.program.empty()) return make_error(log_code::invalid_argument, "compute pipeline '" + d.name + "': no program");
    return pipelines_.insert(vertex_format{});
}

result<vertex_format> null_backend::pipeline_vertex_format(pipeline_handle h) {
    const vertex_format* f = pipelines_.get(h);
    if (!f) return not_live(pipelines_.state(h), "pipeline_vertex_format", "pipeline", h);
    return *f;
}

// The null backend compiles nothing, so it knows no program's reads.
result<program_contract> null_backend::describe_program(const std::string& program) {
    return make_error(log_code::unsupported, "describe_program: the null backend compiles no programs ('" + program + "')");
}

result<parameter_block_handle> null_backend::create_parameter_block(const parameter_block_desc&) { return parameters_.insert(0); }
status null_backend::create_program(const program_desc& d) {
    if (d.name.empty()) return make_error(log_code::invalid_argument, "create_program: the program has no name");
    return {};
}

result<render_target_handle> null_backend::create_render_target(const render_target_desc& d) {
    if (status s = check_attachments(d); !s) return s.err();
    const extent2d e = target_extent(d, size_);
    const render_target_bytes bytes = target_bytes(d, e);
    texture_handle color, depth;
    if (d.has_color) {
        auto c = target_part(d, e, bytes.color, d.color_format, "colour");
        if (!c) return c.err();
        color = *c;
    }
    if (d.has_depth) {
        auto z = target_part(d, e, bytes.depth, d.depth_format, "depth");
        if (!z) {
            if (color.valid()) free_texture(color);
            return z.err();
        }
        depth = *z;
    }
    return targets_.insert({e.width, e.height, d.scale, color, depth});
}

extent2d null_backend::default_target_size() const { return size_; }
status null_backend::resize(std::uint32_t width, std::uint32_t height) {
    if (width == 0 || height == 0)
        return make_error(log_code::invalid_argument, "resize: " + std::to_string(width) + "x" + std::to_string(height) + " has a side of 0");
    size_ = {width, height};
    targets_.for_each([&](render_target_handle, render_target_record& t) {
        if (t.scale > 0.0f) t.width = scaled_side(width, t.scale), t.height = scaled_side(height, t.scale);
    });
    return {};
}

result<texture_handle> null_backend::target_texture(render_target_handle h) {
    const render_target_record* t = targets_.get(h);
    if (!t) return not_live(targets_.state(h), "target_texture", "render target", h);
    if (!t->color.valid()) return make_error(log_code::invalid_argument, "target_texture: the target has no colour");
    return t->color;
}

result<texture_handle> null_backend::target_depth_texture(render_target_handle h) {
    const render_target_record* t = targets_.get(h);
    if (!t) return not_live(targets_.state(h), "target_depth_texture", "render target", h);
    if (!t->depth.valid()) return make_error(log_code::invalid_argument, "target_depth_texture: the target has no depth");
    return t->depth;
}

status null_backend::destroy(buffer_handle h) {
    if (const buffer_record* b = buffers_.get(h)) ledger_.free(b->charged);
    return erase(buffers_, h, "buffer");
}
status null_backend::destroy(texture_handle h) {
    if (const std::uint64_t* bytes = textures_.get(h)) ledger_.free(*bytes);
    return erase(textures_, h, "texture");
}
status null_backend::destroy(pipeline_handle h) { return erase(pipelines_, h, "pipeline"); }
status null_backend::destroy(parameter_block_handle h) { return erase(parameters_, h, "parameter block"); }
status null_backend::destroy(render_target_handle h) {
    if (const render_target_record* t = targets_.get(h)) {
        if (t->color.valid()) free_texture(t->color);
        if (t->depth.valid()) free_texture(t->depth);
    }
    return erase(targets_, h, "render target");
}

status null_backend::update_buffer(buffer_handle h, std::uint64_t offset, std::span<const std::byte> bytes) {
    buffer_record* b = buffers_.get(h);
    if (!b) return not_live(buffers_.state(h), "update_buffer", "buffer", h);
    if (status s = check_update(b->name, b->size, offset, bytes.size()); !s) return s;
    if (b->bytes && !bytes.empty()) std::copy(bytes.begin(), bytes.end(), b->bytes.get() + offset);
    return {};
}

result<std::span<std::byte>> null_backend::map_buffer(buffer_handle h) {
    buffer_record* b = buffers_.get(h);
    if (!b) return not_live(buffers_.state(h), "map_buffer", "buffer", h);
    if (b->usage != buffer_usage::mapped) return not_mapped(b->name, b->usage);
    return std::span<std::byte>(b->bytes.get(), std::size_t(b->size));
}

status null_backend::execute_part(const command_stream& part) { return run(part); }
status null_backend::finish() { return {}; }
result<std::vector<std::byte>> null_backend::read_buffer(buffer_handle h, std::uint64_t offset, std::uint64_t size) {
    const buffer_record* b = buffers_.get(h);
    if (!b) return not_live(buffers_.state(h), "read_buffer", "buffer", h);
    if (!b->bytes)
        return make_error(log_code::unsupported, "read_buffer: the null backend runs no GPU work, so buffer '" + b->name +
                                                     "' (" + std::string(to_string(b->usage)) + ") has no contents to read");
    auto n = read_range(b->name, b->size, offset, size);
    if (!n) return n.err();
    const std::byte* from = b->bytes.get() + offset;
    return std::vector<std::byte>(from, from + *n);
}

status null_backend::read_buffer_into(buffer_handle h, std::uint64_t offset, std::span<std::byte> into) {
    if (into.empty()) return {};
    auto bytes = read_buffer(h, offset, into.size());
    if (!bytes) return bytes.err();
    std::memcpy(into.data(), bytes->data(), into.size());
    return {};
}

status null_backend::read_pixels_into(render_target_handle, image_rgba8&) {
    return make_error(log_code::unsupported, "the null backend draws nothing, so it has no pixels to read");
}

std::vector<gpu_pass_time> null_backend::gpu_times() { return {}; }  // no GPU
backend_counters null_backend::counters() const { return counters_; }
std::vector<named_count> null_backend::details() const { return {}; }

status null_backend::execute(const command_stream& stream) {
    status s = run(stream);
    ++counters_.frames;
    return s;
}

// What a frame holds, as the stream counted it while it was recorded. The checks are the
// validating layer's (validating_backend.hpp): under it, a stream arrives valid and balanced.
status null_backend::run(const command_stream& stream) {
    counters_.commands += stream.command_count();
    counters_.draws += stream.counts().draws;
    return {};
}

}  // namespace

std::unique_ptr<backend> make_null_backend(const backend_options& options) {
    return std::make_unique<null_backend>(options);
}

}  // namespace pace
