#include "pace/null_backend.hpp"

#include <string>

#include "pace/handle_error.hpp"
#include "pace/pass_constants.hpp"

namespace pace {

namespace {

struct buffer_record {
    std::uint64_t size;
    buffer_usage usage;
    std::string name;
};
struct render_target_record {
    std::uint32_t width, height;
    texture_handle color, depth;  // either may be absent
};

class null_backend final : public backend {
public:
    explicit null_backend(const backend_options& o) : options_(o) {}

    std::string_view name() const override { return "null"; }
    device_info device() const override { return {"null device", "no rasterizer"}; }

    result<buffer_handle> create_buffer(const buffer_desc& d) override {
        auto size = checked_size(d);
        if (!size) return size.err();
        return buffers_.insert({*size, d.usage, d.name});
    }
    result<texture_handle> create_texture(const texture_desc& d) override {
        if (d.width == 0 || d.height == 0) return make_error(log_code::invalid_argument, "texture '" + d.name + "': size is 0");
        return textures_.insert(d.width);
    }
    result<pipeline_handle> create_pipeline(const pipeline_desc& d) override {
        if (d.program.empty()) return make_error(log_code::invalid_argument, "pipeline '" + d.name + "': no program");
        return pipelines_.insert(pipeline_key(d));
    }
    result<parameter_block_handle> create_parameter_block(const parameter_block_desc& d) override {
        if (status s = check_limits(d); !s) return s.err();
        for (const texture_binding& t : d.textures)
            if (textures_.state(t.texture) != handle_state::live)
                return make_error(log_code::stale_handle, "parameter block '" + d.name + "': texture handle not live");
        return parameters_.insert(0);
    }
    result<render_target_handle> create_render_target(const render_target_desc& d) override {
        if (status s = check_attachments(d); !s) return s.err();
        const texture_handle color = d.has_color ? textures_.insert(d.width) : texture_handle{};
        const texture_handle depth = d.has_depth ? textures_.insert(d.width) : texture_handle{};
        return targets_.insert({d.width, d.height, color, depth});
    }
    result<texture_handle> target_texture(render_target_handle h) override {
        const render_target_record* t = targets_.get(h);
        if (!t) return not_live(targets_.state(h), "target_texture", "render target", h);
        if (!t->color.valid()) return make_error(log_code::invalid_argument, "target_texture: the target has no colour");
        return t->color;
    }
    result<texture_handle> target_depth_texture(render_target_handle h) override {
        const render_target_record* t = targets_.get(h);
        if (!t) return not_live(targets_.state(h), "target_depth_texture", "render target", h);
        if (!t->depth.valid()) return make_error(log_code::invalid_argument, "target_depth_texture: the target has no depth");
        return t->depth;
    }

    status destroy(buffer_handle h) override { return erase(buffers_, h, "buffer"); }
    status destroy(texture_handle h) override { return erase(textures_, h, "texture"); }
    status destroy(pipeline_handle h) override { return erase(pipelines_, h, "pipeline"); }
    status destroy(parameter_block_handle h) override { return erase(parameters_, h, "parameter block"); }
    status destroy(render_target_handle h) override {
        if (const render_target_record* t = targets_.get(h)) {
            if (t->color.valid()) textures_.erase(t->color);
            if (t->depth.valid()) textures_.erase(t->depth);
        }
        return erase(targets_, h, "render target");
    }

    status update_buffer(buffer_handle h, std::uint64_t offset, std::span<const std::byte> bytes) override {
        const buffer_record* b = buffers_.get(h);
        if (!b) return not_live(buffers_.state(h), "update_buffer", "buffer", h);
        return check_update(b->name, b->size, offset, bytes.size());
    }

    status execute(const command_stream& stream) override;
    status execute_part(const command_stream& part) override { return run(part); }
    status finish() override { return {}; }

    result<image_rgba8> read_pixels(render_target_handle) override {
        return make_error(log_code::unsupported, "the null backend draws nothing, so it has no pixels to read");
    }

    std::vector<gpu_pass_time> gpu_times() override { return {}; }  // no GPU
    backend_counters counters() const override { return counters_; }
    std::vector<named_count> details() const override { return {}; }

private:
    template <class Pool, class H>
    status erase(Pool& pool, H h, const char* what) {
        if (!pool.erase(h)) return not_live(pool.state(h), "destroy", what, h);
        return {};
    }


    backend_options options_;
    handle_pool<buffer_record, buffer_tag> buffers_;
    handle_pool<std::uint32_t, texture_tag> textures_;
    handle_pool<std::uint64_t, pipeline_tag> pipelines_;
    handle_pool<int, parameter_block_tag> parameters_;
    handle_pool<render_target_record, render_target_tag> targets_;
    backend_counters counters_;
    // What a frame has bound so far: it carries over from part to part.
    struct frame_state {
        bool in_pass = false, have_pipeline = false, have_index = false;
    } frame_;
    status run(const command_stream& stream);
};

status null_backend::execute(const command_stream& stream) {
    status first = run(stream);
    if (frame_.in_pass) {
        ++counters_.errors;
        error e = make_error(log_code::invalid_argument, "stream ends inside a pass");
        log(log_level::error, e.code, e.message);
        if (first.ok()) first = std::move(e);
    }
    frame_ = {};
    ++counters_.frames;
    return first;
}

status null_backend::run(const command_stream& stream) {
    status first;
    bool& in_pass = frame_.in_pass;
    bool& have_pipeline = frame_.have_pipeline;
    bool& have_index = frame_.have_index;
    auto fail = [&](error e) {
        ++counters_.errors;
        log(log_level::error, e.code, e.message);
        if (first.ok()) first = std::move(e);
    };
    auto check = [&](auto& pool, auto h, const char* where, const char* what) {
        if (pool.state(h) != handle_state::live) {
            fail(not_live(pool.state(h), where, what, h));
            return false;
        }
        return true;
    };
    dispatch(stream, [&](const auto& c) {
        using C = std::remove_cvref_t<decltype(c)>;
        ++counters_.commands;
        if constexpr (std::is_same_v<C, begin_pass_cmd>) {
            if (in_pass) fail(make_error(log_code::invalid_argument, "begin_pass inside a pass"));
            if (c.target.valid()) check(targets_, c.target, "begin_pass", "render target");
            in_pass = true;
            have_pipeline = have_index = false;
        } else if constexpr (std::is_same_v<C, end_pass_cmd>) {
            if (!in_pass) fail(make_error(log_code::invalid_argument, "end_pass outside a pass"));
            in_pass = false;
        } else if constexpr (std::is_same_v<C, bind_pipeline_cmd>) {
            have_pipeline = check(pipelines_, c.pipeline, "bind_pipeline", "pipeline");
        } else if constexpr (std::is_same_v<C, bind_vertex_buffer_cmd>) {
            check(buffers_, c.buffer, "bind_vertex_buffer", "buffer");
        } else if constexpr (std::is_same_v<C, bind_index_buffer_cmd>) {
            have_index = check(buffers_, c.buffer, "bind_index_buffer", "buffer");
        } else if constexpr (std::is_same_v<C, bind_instances_cmd>) {
            check(buffers_, c.buffer, "bind_instances", "buffer");
        } else if constexpr (std::is_same_v<C, bind_parameters_cmd>) {
            check(parameters_, c.parameters, "bind_parameters", "parameter block");
        } else if constexpr (std::is_same_v<C, set_pass_constants_cmd>) {
            if (c.data.size != sizeof(pass_constants))
                fail(make_error(log_code::invalid_argument, "set_pass_constants: " + std::to_string(c.data.size) +
                                                                " bytes, expected " + std::to_string(sizeof(pass_constants))));
        } else if constexpr (std::is_same_v<C, update_buffer_cmd>) {
            if (status s = update_buffer(c.buffer, c.offset, stream.data(c.data)); !s) fail(s.err());
        } else if constexpr (std::is_same_v<C, draw_indexed_cmd>) {
            if (!in_pass || !have_pipeline || !have_index)
                fail(make_error(log_code::invalid_argument, "draw_indexed outside a pass or without pipeline and index buffer"));
            ++counters_.draws;
        }
    });
    return first;
}

}  // namespace

std::unique_ptr<backend> make_null_backend(const backend_options& options) {
    return std::make_unique<null_backend>(options);
}

}  // namespace pace
