#include "pace/device/validating_backend.hpp"

#include <map>
#include <optional>
#include <string>
#include <unordered_map>

#include "pace/device/handle_error.hpp"
#include "pace/device/pass_constants.hpp"

namespace pace {

namespace {

// What the layer knows of each object it saw created: enough to check the calls and commands
// that name it. Keyed by pool index; the latest generation tells a stale handle from an invalid one.
template <class Tag, class T>
class object_table {
public:
    void add(handle<Tag> h, T info) { slots_[h.index] = {h.generation, true, std::move(info)}; }
    void remove(handle<Tag> h) {
        if (auto it = slots_.find(h.index); it != slots_.end() && it->second.generation == h.generation) it->second.live = false;
    }
    const T* get(handle<Tag> h) const {
        auto it = slots_.find(h.index);
        return it != slots_.end() && it->second.live && it->second.generation == h.generation ? &it->second.info : nullptr;
    }
    std::uint64_t live_count() const {
        std::uint64_t n = 0;
        for (const auto& [index, s] : slots_) n += s.live;
        return n;
    }
    template <class F>
    void for_each_live(F&& f) {
        for (auto& [index, s] : slots_)
            if (s.live) f(s.info);
    }
    handle_state state(handle<Tag> h) const {
        if (get(h)) return handle_state::live;
        auto it = slots_.find(h.index);
        if (h.generation == 0 || it == slots_.end() || h.generation > it->second.generation) return handle_state::invalid;
        return handle_state::stale;
    }

private:
    struct slot {
        std::uint32_t generation = 0;
        bool live = false;
        T info;
    };
    std::unordered_map<std::uint32_t, slot> slots_;
};

struct buffer_info {
    std::uint64_t size;
    buffer_usage usage;
    std::string name;
    buffer_kind kind = buffer_kind::vertex;
};
struct texture_info {
    bool owned_by_target;
    std::string name;
    std::uint32_t width = 0, height = 0;
    texture_format format = texture_format::rgba8;
    bool mipmaps = false;
};
struct target_info {
    std::uint32_t width, height;
    float scale;  // above 0: follows the default target
    bool has_color, has_depth;
    texture_handle color, depth;  // once asked for: they go with the target
    std::uint32_t samples = 1;
    texture_format depth_format = texture_format::depth32f;
};
struct parameters_info {
    std::string name;
    std::uint32_t constants_size = 0;
    std::vector<texture_handle> textures;
};
// What a pipeline's program reads: as its compile reflected it (describe_program), for built-in
// programs and the application's alike; where the backend compiles nothing (null), as its
// program_desc declared it.
struct pipeline_info {
    std::string name, program;
    std::optional<std::uint32_t> constants_size, textures;
    bool compute = false;
};

std::string dims(std::uint32_t w, std::uint32_t h) { return std::to_string(w) + "x" + std::to_string(h); }

class validating_backend final : public backend {
public:
    validating_backend(std::unique_ptr<backend> inner, const validation_limits& limits)
        : inner_(std::move(inner)), limits_(limits) {}

    std::string_view name() const override { return inner_->name(); }
    device_info device() const override { return inner_->device(); }
    std::uint32_t frame_latency() const override { return inner_->frame_latency(); }
    backend* wrapped() override { return inner_.get(); }

    // Every call checked first (checked_* below), generated from backend_api.inc.
#define PACE_VALIDATED_CALL(ret, fn, params, args, qual) \
    ret fn params qual override { return checked_##fn args; }
    PACE_BACKEND_CALLS(PACE_VALIDATED_CALL)
    PACE_BACKEND_FRAME_CALLS(PACE_VALIDATED_CALL)
#undef PACE_VALIDATED_CALL

private:
    error report(error e) const {
        ++errors_;
        log(log_level::error, e.code, "validation: " + e.message);
        return e;
    }
    template <class Table, class H>
    bool live(const Table& t, H h, std::string_view where, std::string_view what, status& s) const {
        if (t.state(h) == handle_state::live) return true;
        s = report(not_live(t.state(h), where, what, h));
        return false;
    }

    result<buffer_handle> checked_create_buffer(const buffer_desc& d) {
        auto size = checked_size(d);
        if (!size) return report(size.err());
        auto h = inner_->create_buffer(d);
        if (h) buffers_.add(*h, {*size, d.usage, d.name, d.kind});
        return h;
    }
    result<texture_handle> checked_create_texture(const texture_desc& d) {
        if (d.width == 0 || d.height == 0 || d.width > limits_.max_texture_size || d.height > limits_.max_texture_size)
            return report(make_error(log_code::validate_texture_size, "texture '" + d.name + "': " + dims(d.width, d.height) +
                                                                          "; each side must be 1 to " +
                                                                          std::to_string(limits_.max_texture_size)));
        const std::size_t bytes = std::size_t(d.width) * d.height * bytes_per_texel(d.format);
        if (!d.pixels.empty() && d.pixels.size() != bytes)
            return report(make_error(log_code::validate_texture_data,
                                     "texture '" + d.name + "': " + std::to_string(d.pixels.size()) + " bytes of texels for " +
                                         dims(d.width, d.height) + " " + std::string(to_string(d.format)) +
                                         ", which needs " + std::to_string(bytes)));
        if (d.format == texture_format::depth24_stencil8)
            return report(make_error(log_code::validate_texture_data, "texture '" + d.name +
                                                                          "': depth24_stencil8 is a render target's depth format"));
        if (d.generate_mipmaps && !is_color_target_format(d.format))
            return report(make_error(log_code::validate_texture_data, "texture '" + d.name + "': mipmaps of " +
                                                                          std::string(to_string(d.format)) +
                                                                          " are not generated (rgba8 and srgb8_alpha8 only)"));
        auto h = inner_->create_texture(d);
        if (h) textures_.add(*h, {false, d.name, d.width, d.height, d.format, d.generate_mipmaps});
        return h;
    }
    result<pipeline_handle> checked_create_pipeline(const pipeline_desc& d) {
        auto h = inner_->create_pipeline(d);
        if (!h) return h;
        pipelines_.add(*h, reads_of({d.name, d.program, {}, {}}));
        return h;
    }
    pipeline_info reads_of(pipeline_info info) {
        if (auto c = inner_->describe_program(info.program)) {
            info.constants_size = c->constants_size;
            info.textures = c->texture_slots;
        } else if (auto it = programs_.find(info.program); it != programs_.end()) {
            info.constants_size = it->second.constants_size, info.textures = it->second.textures;
        }
        return info;
    }
    result<program_contract> checked_describe_program(const std::string& program) { return inner_->describe_program(program); }
    result<pipeline_handle> checked_create_compute_pipeline(const compute_pipeline_desc& d) {
        auto h = inner_->create_compute_pipeline(d);
        if (!h) return h;
        pipelines_.add(*h, reads_of({d.name, d.program, {}, {}, true}));
        return h;
    }
    result<vertex_format> checked_pipeline_vertex_format(pipeline_handle h) {
        status s;
        if (!live(pipelines_, h, "pipeline_vertex_format", "pipeline", s)) return s.err();
        return inner_->pipeline_vertex_format(h);
    }
    status checked_create_program(const program_desc& d) {
        if (d.name.empty()) return report(make_error(log_code::invalid_argument, "create_program: the program has no name"));
        if (programs_.count(d.name))
            return report(make_error(log_code::invalid_argument, "program '" + d.name + "': a program of that name exists"));
        status s = inner_->create_program(d);
        if (s) programs_[d.name] = {d.constants_size, d.textures};
        return s;
    }
    result<parameter_block_handle> checked_create_parameter_block(const parameter_block_desc& d) {
        if (status s = check_limits(d); !s) return report(s.err());
        status s;
        for (const texture_binding& t : d.textures) {
            if (!live(textures_, t.texture, "parameter block '" + d.name + "'", "texture", s)) return s.err();
            const texture_info& ti = *textures_.get(t.texture);
            if (ti.format == texture_format::r32ui && t.sampler.filter != texture_filter::nearest)
                return report(make_error(log_code::validate_texture_data,
                                         "parameter block '" + d.name + "': texture '" + ti.name +
                                             "' (r32ui) is sampled with filtering; integer textures take nearest"));
        }
        auto h = inner_->create_parameter_block(d);
        if (h) {
            parameters_info info{d.name, std::uint32_t(d.constants.size()), {}};
            for (const texture_binding& t : d.textures) info.textures.push_back(t.texture);
            parameters_.add(*h, std::move(info));
        }
        return h;
    }
    result<render_target_handle> checked_create_render_target(const render_target_desc& d) {
        if (status s = check_attachments(d); !s) return report(s.err());
        const extent2d e = target_extent(d, {limits_.default_width, limits_.default_height});
        if (e.width > limits_.max_texture_size || e.height > limits_.max_texture_size)
            return report(make_error(log_code::validate_target_size, "render target '" + d.name + "': " + dims(e.width, e.height) +
                                                                         "; each side must be at most " +
                                                                         std::to_string(limits_.max_texture_size)));
        auto h = inner_->create_render_target(d);
        if (h) targets_.add(*h, {e.width, e.height, d.scale, d.has_color, d.has_depth, {}, {}, d.samples, d.depth_format});
        return h;
    }
    extent2d checked_default_target_size() const { return inner_->default_target_size(); }
    status checked_resize(std::uint32_t width, std::uint32_t height) {
        if (width == 0 || height == 0 || width > limits_.max_texture_size || height > limits_.max_texture_size)
            return report(make_error(log_code::validate_target_size, "resize: " + dims(width, height) + "; each side must be 1 to " +
                                                                         std::to_string(limits_.max_texture_size)));
        if (frame_open_)
            return report(make_error(log_code::validate_resize_in_frame,
                                     "resize: a frame is open (handed over in parts); resize between frames"));
        // A target made with a scale must stay within the limit too.
        std::string too_big;
        targets_.for_each_live([&](const target_info& t) {
            if (t.scale > 0.0f && (scaled_side(width, t.scale) > limits_.max_texture_size ||
                                   scaled_side(height, t.scale) > limits_.max_texture_size))
                too_big = dims(scaled_side(width, t.scale), scaled_side(height, t.scale));
        });
        if (!too_big.empty())
            return report(make_error(log_code::validate_target_size, "resize: " + dims(width, height) +
                                                                         " makes a scaled render target " + too_big +
                                                                         "; each side must be at most " +
                                                                         std::to_string(limits_.max_texture_size)));
        status s = inner_->resize(width, height);
        if (!s) return s;
        limits_.default_width = width;
        limits_.default_height = height;
        targets_.for_each_live([&](target_info& t) {
            if (t.scale > 0.0f) t.width = scaled_side(width, t.scale), t.height = scaled_side(height, t.scale);
        });
        return s;
    }

    template <class Table, class H>
    status destroy_in(Table& t, H h, const char* what) {
        status s;
        if (!live(t, h, "destroy", what, s)) return s;
        s = inner_->destroy(h);
        if (s) t.remove(h);
        return s;
    }
    status checked_destroy(buffer_handle h) { return destroy_in(buffers_, h, "buffer"); }
    status checked_destroy(texture_handle h) {
        if (const texture_info* t = textures_.get(h); t && t->owned_by_target)
            return report(make_error(log_code::validate_target_texture_owned,
                                     "destroy: texture " + std::to_string(h.index) + ":" + std::to_string(h.generation) +
                                         " belongs to a render target; it goes when the target is destroyed"));
        return destroy_in(textures_, h, "texture");
    }
    status checked_destroy(pipeline_handle h) { return destroy_in(pipelines_, h, "pipeline"); }
    status checked_destroy(parameter_block_handle h) { return destroy_in(parameters_, h, "parameter block"); }
    status checked_destroy(render_target_handle h) {
        const target_info* t = targets_.get(h);
        const target_info copy = t ? *t : target_info{};
        status s = destroy_in(targets_, h, "render target");
        if (s && copy.color.valid()) textures_.remove(copy.color);
        if (s && copy.depth.valid()) textures_.remove(copy.depth);
        return s;
    }

    result<texture_handle> target_texture_of(render_target_handle h, bool depth) {
        const char* where = depth ? "target_depth_texture" : "target_texture";
        status s;
        if (h.valid() && !live(targets_, h, where, "render target", s)) return s.err();
        if (h.valid()) {
            const target_info& t = *targets_.get(h);
            if (!(depth ? t.has_depth : t.has_color))
                return report(make_error(log_code::validate_target_attachment,
                                         std::string(where) + ": the target has no " + (depth ? "depth" : "colour")));
            if (depth && t.samples > 1)
                return report(make_error(log_code::validate_target_attachment,
                                         std::string(where) + ": the target is multisampled; its depth is not sampled"));
        }
        auto tex = depth ? inner_->target_depth_texture(h) : inner_->target_texture(h);
        if (tex) {
            textures_.add(*tex, {true, where, 0, 0, texture_format::rgba8, false});
            if (h.valid()) {
                target_info info = *targets_.get(h);
                (depth ? info.depth : info.color) = *tex;
                targets_.add(h, info);
            }
        }
        return tex;
    }
    result<texture_handle> checked_target_texture(render_target_handle h) { return target_texture_of(h, false); }
    result<texture_handle> checked_target_depth_texture(render_target_handle h) { return target_texture_of(h, true); }

    status checked_update_buffer(buffer_handle h, std::uint64_t offset, std::span<const std::byte> bytes) {
        status s;
        if (!live(buffers_, h, "update_buffer", "buffer", s)) return s;
        const buffer_info& b = *buffers_.get(h);
        if (status range = check_update(b.name, b.size, offset, bytes.size()); !range) return report(range.err());
        return inner_->update_buffer(h, offset, bytes);
    }
    result<std::span<std::byte>> checked_map_buffer(buffer_handle h) {
        status s;
        if (!live(buffers_, h, "map_buffer", "buffer", s)) return s.err();
        const buffer_info& b = *buffers_.get(h);
        if (b.usage != buffer_usage::mapped) return report(not_mapped(b.name, b.usage));
        return inner_->map_buffer(h);
    }
    result<std::vector<std::byte>> checked_read_buffer(buffer_handle h, std::uint64_t offset, std::uint64_t size) {
        status s;
        if (!live(buffers_, h, "read_buffer", "buffer", s)) return s.err();
        const buffer_info& b = *buffers_.get(h);
        auto n = read_range(b.name, b.size, offset, size);
        if (!n) return report(make_error(log_code::validate_buffer_offset, n.err().message));
        if (frame_open_)
            return report(make_error(log_code::validate_read_in_frame,
                                     "read_buffer: a frame is open (handed over in parts); read between frames"));
        return inner_->read_buffer(h, offset, *n);
    }
    status checked_read_buffer_into(buffer_handle h, std::uint64_t offset, std::span<std::byte> into) {
        status s;
        if (!live(buffers_, h, "read_buffer", "buffer", s)) return s.err();
        if (into.empty()) return {};
        const buffer_info& b = *buffers_.get(h);
        auto n = read_range(b.name, b.size, offset, into.size());
        if (!n) return report(make_error(log_code::validate_buffer_offset, n.err().message));
        if (frame_open_)
            return report(make_error(log_code::validate_read_in_frame,
                                     "read_buffer: a frame is open (handed over in parts); read between frames"));
        return inner_->read_buffer_into(h, offset, into);
    }
    status checked_read_pixels_into(render_target_handle t, image_rgba8& into) {
        status s;
        if (t.valid() && !live(targets_, t, "read_pixels", "render target", s)) return s.err();
        return inner_->read_pixels_into(t, into);
    }
    backend_counters checked_counters() const {
        backend_counters c = inner_->counters();
        c.errors += errors_;
        return c;
    }
    // The backend's own figures, and the live objects of each kind (the soak watches them).
    std::vector<named_count> checked_details() const {
        std::vector<named_count> d = inner_->details();
        d.push_back({"objects.buffers", buffers_.live_count()});
        d.push_back({"objects.textures", textures_.live_count()});
        d.push_back({"objects.pipelines", pipelines_.live_count()});
        d.push_back({"objects.parameter_blocks", parameters_.live_count()});
        d.push_back({"objects.render_targets", targets_.live_count()});
        return d;
    }
    std::vector<gpu_pass_time> checked_gpu_times() { return inner_->gpu_times(); }
    status checked_finish() { return inner_->finish(); }

    status checked_execute(const command_stream& stream) { return run(stream, true); }
    status checked_execute_part(const command_stream& part) { return run(part, false); }

    status run(const command_stream& stream, bool ends_frame);

    // The frame's state as the commands so far left it (it carries over from part to part).
    struct frame_state {
        bool in_pass = false, in_range = false;
        std::uint32_t target_width = 0, target_height = 0;
        bool pipeline = false;
        const pipeline_info* program = nullptr;        // the bound pipeline's
        const parameters_info* parameters = nullptr;   // the bound block
        const buffer_info* index = nullptr;
        std::uint64_t index_offset = 0, index_size = 4;
        const buffer_info* instances = nullptr;
        std::uint64_t instance_offset = 0;
        int groups = 0, groups_at_pass = 0;
        const pipeline_info* compute = nullptr;  // outside passes: the bound compute pipeline
    };
    struct checker;

    std::unique_ptr<backend> inner_;
    validation_limits limits_;
    object_table<buffer_tag, buffer_info> buffers_;
    object_table<texture_tag, texture_info> textures_;
    object_table<pipeline_tag, pipeline_info> pipelines_;
    struct declared {
        std::optional<std::uint32_t> constants_size, textures;
    };
    std::map<std::string, declared> programs_;  // made by create_program, as declared
    object_table<parameter_block_tag, parameters_info> parameters_;
    object_table<render_target_tag, target_info> targets_;
    frame_state frame_;
    bool frame_open_ = false;  // execute_part handed over a part; execute has not ended the frame
    command_stream valid_;  // a stream's valid commands, built only once a mistake is met
    mutable std::uint64_t errors_ = 0;
};

// One check per command: true keeps it. Each mistake is reported once, with its own code.
struct validating_backend::checker {
    validating_backend& v;
    const command_stream& stream;
    frame_state& f;
    status first;

    bool fail(log_code code, std::string message) {
        error e = v.report(make_error(code, std::move(message)));
        if (first.ok()) first = std::move(e);
        return false;
    }
    template <class Table, class H>
    bool live(const Table& t, H h, const char* where, const char* what) {
        status s;
        if (v.live(t, h, where, what, s)) return true;
        if (first.ok()) first = s;
        return false;
    }
    // Where the command may appear: command_list.inc's scope column, checked before the
    // command's own check.
    template <class C>
    bool in_scope(const C&) {
        // The name only for a message: this runs before every command.
        auto name = [] { return std::string(to_string(C::type)); };
        switch (C::scope) {
            case command_scope::opens_pass:
                if (!f.in_pass) return true;
                return fail(log_code::validate_pass_inside_pass, name() + " inside a pass; end the open pass first");
            case command_scope::closes_pass:
                if (f.in_pass) return true;
                return fail(log_code::validate_end_pass_outside_pass, name() + " outside a pass");
            case command_scope::between_passes:
                if (!f.in_pass) return true;
                return fail(log_code::validate_command_inside_pass,
                            name() + " inside a pass: compute work, copies, barriers and updates go between passes");
            case command_scope::in_pass:
                if (f.in_pass) return true;
                return fail(log_code::validate_command_outside_pass, name() + " outside a pass");
            case command_scope::outside_ranges:
                if (!f.in_range) return true;
                return fail(log_code::validate_command_inside_range,
                            name() + " inside a draw range: a range holds viewport, scissor, binds and draws only");
            case command_scope::anywhere: return true;
        }
        return true;
    }
    bool rect(log_code code, const char* what, std::int32_t x, std::int32_t y, std::int32_t w, std::int32_t h, bool empty_ok) {
        const std::int64_t x1 = std::int64_t(x) + w, y1 = std::int64_t(y) + h;
        if (x >= 0 && y >= 0 && (empty_ok ? w >= 0 && h >= 0 : w > 0 && h > 0) && x1 <= f.target_width && y1 <= f.target_height)
            return true;
        return fail(code, std::string(what) + " (" + std::to_string(x) + ", " + std::to_string(y) + ") " + std::to_string(w) +
                              "x" + std::to_string(h) + " does not lie inside the " + dims(f.target_width, f.target_height) +
                              " target");
    }
    const buffer_info* buffer(buffer_handle h, const char* where) {
        return live(v.buffers_, h, where, "buffer") ? v.buffers_.get(h) : nullptr;
    }
    bool offset_in(const buffer_info& b, std::uint64_t offset, const char* where) {
        if (offset <= b.size) return true;
        return fail(log_code::validate_buffer_offset, std::string(where) + ": offset " + std::to_string(offset) +
                                                          " past the end of buffer '" + b.name + "' (" +
                                                          std::to_string(b.size) + " bytes)");
    }

    bool check(const begin_pass_cmd& c) {
        std::uint32_t w = v.limits_.default_width, h = v.limits_.default_height;
        if (c.target.valid()) {
            if (!live(v.targets_, c.target, "begin_pass", "render target")) return false;
            const target_info& t = *v.targets_.get(c.target);
            w = t.width;
            h = t.height;
        }
        // A pass starts with nothing bound, and ends the compute scope's bindings too.
        f = frame_state{.in_pass = true, .target_width = w, .target_height = h, .groups = f.groups, .groups_at_pass = f.groups};
        return true;
    }
    bool check(const end_pass_cmd&) {
        if (f.groups != f.groups_at_pass) {
            fail(log_code::validate_debug_group_unbalanced, "end_pass with " + std::to_string(f.groups - f.groups_at_pass) +
                                                                " debug group(s) of the pass still open; they are closed here");
            return false;  // the caller closes them, then ends the pass
        }
        f.in_pass = f.in_range = false;
        return true;
    }
    bool check(const set_viewport_cmd& c) {
        return rect(log_code::validate_viewport, "viewport", c.x, c.y, c.width, c.height, false);
    }
    bool check(const set_scissor_cmd& c) {
        return !c.enabled || rect(log_code::validate_scissor, "scissor", c.x, c.y, c.width, c.height, true);
    }
    bool check(const bind_pipeline_cmd& c) {
        f.pipeline = live(v.pipelines_, c.pipeline, "bind_pipeline", "pipeline");
        f.program = f.pipeline ? v.pipelines_.get(c.pipeline) : nullptr;
        if (f.program && f.program->compute) {
            f.pipeline = false;
            f.program = nullptr;
            return fail(log_code::validate_pipeline_kind, "bind_pipeline: '" + v.pipelines_.get(c.pipeline)->name +
                                                              "' is a compute pipeline; bind it with bind_compute_pipeline");
        }
        return f.pipeline;
    }
    bool check(const bind_vertex_buffer_cmd& c) {
        if (c.stream >= vertex_format::max_streams)
            return fail(log_code::validate_vertex_stream, "bind_vertex_buffer: stream " + std::to_string(c.stream) +
                                                              "; streams are 0 to " + std::to_string(vertex_format::max_streams - 1));
        const buffer_info* b = buffer(c.buffer, "bind_vertex_buffer");
        if (b && b->kind == buffer_kind::index)
            return fail(log_code::validate_buffer_kind, "bind_vertex_buffer: buffer '" + b->name + "' is an index buffer");
        return b && offset_in(*b, c.offset, "bind_vertex_buffer");
    }
    bool check(const bind_index_buffer_cmd& c) {
        f.index = nullptr;
        if (c.format != std::uint32_t(index_type::u16) && c.format != std::uint32_t(index_type::u32))
            return fail(log_code::validate_index_format, "bind_index_buffer: format " + std::to_string(c.format) +
                                                             " is neither u16 (0) nor u32 (1)");
        const buffer_info* b = buffer(c.buffer, "bind_index_buffer");
        if (b && b->kind != buffer_kind::index && b->kind != buffer_kind::storage)  // storage: indices a compute pass wrote
            return fail(log_code::validate_buffer_kind, "bind_index_buffer: buffer '" + b->name + "' is a " +
                                                            std::string(to_string(b->kind)) + " buffer, not an index buffer");
        if (!b || !offset_in(*b, c.offset, "bind_index_buffer")) return false;
        const std::uint64_t size = size_of(index_type(c.format));
        if (c.offset % size != 0)
            return fail(log_code::validate_buffer_offset, "bind_index_buffer: offset " + std::to_string(c.offset) +
                                                              " is not a multiple of the index size " + std::to_string(size));
        f.index = b;
        f.index_offset = c.offset;
        f.index_size = size;
        return true;
    }
    // Outside a pass, for the compute work that follows.
    bool check(const bind_parameters_cmd& c) {
        if (!live(v.parameters_, c.parameters, "bind_parameters", "parameter block")) return false;
        for (texture_handle t : v.parameters_.get(c.parameters)->textures)
            if (!live(v.textures_, t, "bind_parameters", "texture of the block")) return false;
        f.parameters = v.parameters_.get(c.parameters);
        return true;
    }
    // The bound block gives the program what it reads (its contract: describe_program).
    bool parameters_fit(command_type t) {
        if (!f.program) return true;
        const pipeline_info& p = *f.program;
        const std::string who = std::string(to_string(t)) + ": pipeline '" + p.name + "' (program '" + p.program + "') reads ";
        if (!f.parameters) {
            if (p.constants_size.value_or(0) == 0 && p.textures.value_or(0) == 0) return true;
            return fail(log_code::validate_parameters_mismatch,
                        who + std::to_string(p.constants_size.value_or(0)) + " bytes of material constants and " +
                            std::to_string(p.textures.value_or(0)) + " texture(s); no parameter block is bound");
        }
        const parameters_info& b = *f.parameters;
        if (p.constants_size && b.constants_size < *p.constants_size)
            return fail(log_code::validate_parameters_mismatch, who + std::to_string(*p.constants_size) +
                                                                    " bytes of material constants; parameter block '" + b.name +
                                                                    "' has " + std::to_string(b.constants_size));
        if (p.textures && b.textures.size() < *p.textures)
            return fail(log_code::validate_parameters_mismatch, who + std::to_string(*p.textures) + " texture(s); parameter block '" +
                                                                    b.name + "' has " + std::to_string(b.textures.size()));
        return true;
    }
    bool check(const bind_instances_cmd& c) {
        f.instances = nullptr;
        const buffer_info* b = buffer(c.buffer, "bind_instances");
        if (!b || !offset_in(*b, c.offset, "bind_instances")) return false;
        f.instances = b;
        f.instance_offset = c.offset;
        return true;
    }
    // Outside a pass, for the compute work that follows; a pass sets its own.
    bool check(const set_pass_constants_cmd& c) {
        if (c.data.size == sizeof(pass_constants)) return true;
        return fail(log_code::validate_pass_constants_size, "set_pass_constants: " + std::to_string(c.data.size) +
                                                                " bytes; the pass constants are " +
                                                                std::to_string(sizeof(pass_constants)));
    }
    bool check(const update_buffer_cmd& c) {
        const buffer_info* b = buffer(c.buffer, "update_buffer");
        if (!b) return false;
        if (status s = check_update(b->name, b->size, c.offset, c.data.size); !s) {
            error e = v.report(s.err());
            if (first.ok()) first = std::move(e);
            return false;
        }
        if (f.in_pass && b->usage != buffer_usage::dynamic_discardable)
            return fail(log_code::validate_update_inside_pass,
                        "update_buffer of '" + b->name + "' (" + std::string(to_string(b->usage)) +
                            ") inside a pass: only dynamic_discardable buffers are rewritten while a pass draws");
        return true;
    }
    bool check(const draw_indexed_cmd& c) {
        if (!drawable(c.type)) return false;
        const std::uint64_t end = f.index_offset + (std::uint64_t(c.first_index) + c.index_count) * f.index_size;
        if (end > f.index->size)
            return fail(log_code::validate_draw_index_range,
                        "draw_indexed: indices " + std::to_string(c.first_index) + " to " +
                            std::to_string(std::uint64_t(c.first_index) + c.index_count) + " reach past index buffer '" +
                            f.index->name + "' (" + std::to_string(f.index->size) + " bytes)");
        if (c.instance_count > v.limits_.max_instances_per_draw)
            return fail(log_code::validate_draw_instance_range, "draw_indexed: " + std::to_string(c.instance_count) +
                                                                    " instances; a draw takes at most " +
                                                                    std::to_string(v.limits_.max_instances_per_draw));
        if (f.instances) {
            const std::uint64_t need =
                f.instance_offset + (std::uint64_t(c.first_instance) + c.instance_count) * instance_stride;
            if (need > f.instances->size)
                return fail(log_code::validate_draw_instance_range,
                            "draw_indexed: instances " + std::to_string(c.first_instance) + " to " +
                                std::to_string(std::uint64_t(c.first_instance) + c.instance_count) +
                                " reach past instance buffer '" + f.instances->name + "' (" +
                                std::to_string(f.instances->size) + " bytes)");
        }
        return true;
    }
    bool check(const debug_group_begin_cmd&) {
        ++f.groups;
        return true;
    }
    bool check(const debug_group_end_cmd&) {
        if (f.groups > (f.in_pass ? f.groups_at_pass : 0)) {
            --f.groups;
            return true;
        }
        return fail(log_code::validate_debug_group_unbalanced, "debug_group_end with no group of its own open");
    }
    bool check(const timestamp_cmd&) { return true; }

    // --- GPU work -----------------------------------------------------------------------------
    // A live storage buffer, or the error naming `where` and its kind.
    const buffer_info* storage(buffer_handle h, const char* where) {
        const buffer_info* b = buffer(h, where);
        if (!b || b->kind == buffer_kind::storage) return b;
        fail(log_code::validate_buffer_kind, std::string(where) + ": buffer '" + b->name + "' is a " +
                                                 std::string(to_string(b->kind)) + " buffer; this takes a storage buffer");
        return nullptr;
    }
    // `bytes` at `offset` (4-byte aligned) lie inside `b`.
    bool records_in(const buffer_info& b, std::uint64_t offset, std::uint64_t bytes, const char* where, const char* what) {
        if (offset % 4 != 0)
            return fail(log_code::validate_buffer_offset, std::string(where) + ": offset " + std::to_string(offset) +
                                                              " of buffer '" + b.name + "' is not a multiple of 4");
        if (offset <= b.size && bytes <= b.size - offset) return true;
        return fail(log_code::validate_indirect_range, std::string(where) + ": " + what + " at bytes " + std::to_string(offset) +
                                                           " to " + std::to_string(offset + bytes) + " reach past buffer '" +
                                                           b.name + "' (" + std::to_string(b.size) + " bytes)");
    }
    bool check(const bind_compute_pipeline_cmd& c) {
        f.compute = nullptr;
        if (!live(v.pipelines_, c.pipeline, "bind_compute_pipeline", "pipeline")) return false;
        const pipeline_info* p = v.pipelines_.get(c.pipeline);
        if (!p->compute)
            return fail(log_code::validate_pipeline_kind, "bind_compute_pipeline: '" + p->name +
                                                              "' is a graphics pipeline; bind it with bind_pipeline in a pass");
        f.compute = p;
        return true;
    }
    bool check(const bind_storage_cmd& c) {
        if (c.slot >= max_storage_buffers)
            return fail(log_code::validate_storage_binding, "bind_storage: slot " + std::to_string(c.slot) + "; slots are 0 to " +
                                                                std::to_string(max_storage_buffers - 1));
        const buffer_info* b = storage(c.buffer, "bind_storage");
        if (!b) return false;
        if (c.offset % storage_offset_alignment != 0)
            return fail(log_code::validate_storage_binding, "bind_storage: offset " + std::to_string(c.offset) + " of buffer '" +
                                                                b->name + "' is not a multiple of " +
                                                                std::to_string(storage_offset_alignment));
        const std::uint64_t end = c.size ? c.offset + c.size : c.offset + 1;
        if (c.offset >= b->size || end > b->size)
            return fail(log_code::validate_storage_binding, "bind_storage: bytes " + std::to_string(c.offset) + " to " +
                                                                std::to_string(c.size ? end : b->size) + " of buffer '" +
                                                                b->name + "' (" + std::to_string(b->size) + " bytes)");
        return true;
    }
    bool dispatchable(command_type t) {
        if (f.compute) return true;
        return fail(log_code::validate_dispatch, std::string(to_string(t)) + " with no compute pipeline bound");
    }
    bool check(const dispatch_cmd& c) {
        if (!dispatchable(c.type)) return false;
        if (c.x <= max_dispatch_groups && c.y <= max_dispatch_groups && c.z <= max_dispatch_groups) return true;
        return fail(log_code::validate_dispatch, "dispatch: " + std::to_string(c.x) + "x" + std::to_string(c.y) + "x" +
                                                     std::to_string(c.z) + " workgroups; each side takes at most " +
                                                     std::to_string(max_dispatch_groups));
    }
    bool check(const dispatch_indirect_cmd& c) {
        if (!dispatchable(c.type)) return false;
        const buffer_info* b = storage(c.buffer, "dispatch_indirect");
        return b && records_in(*b, c.offset, sizeof(dispatch_arguments), "dispatch_indirect", "its arguments");
    }
    // What every indexed draw needs bound; `where` names the draw command.
    bool drawable(command_type t) {
        const std::string where(to_string(t));
        if (!f.pipeline) return fail(log_code::validate_draw_without_pipeline, where + " with no pipeline bound");
        if (!parameters_fit(t)) return false;
        if (!f.index) return fail(log_code::validate_draw_without_index_buffer, where + " with no index buffer bound");
        return true;
    }
    bool indirect_records(const buffer_info& b, std::uint64_t offset, std::uint32_t draws, std::uint32_t stride,
                          const char* where) {
        if (stride != 0 && (stride < sizeof(draw_indexed_arguments) || stride % 4 != 0))
            return fail(log_code::validate_indirect_range, std::string(where) + ": stride " + std::to_string(stride) +
                                                               "; 0 or a multiple of 4 of at least " +
                                                               std::to_string(sizeof(draw_indexed_arguments)));
        if (draws > max_indirect_draws)
            return fail(log_code::validate_indirect_range, std::string(where) + ": " + std::to_string(draws) +
                                                               " draws; one command takes at most " +
                                                               std::to_string(max_indirect_draws));
        const std::uint64_t step = stride ? stride : sizeof(draw_indexed_arguments);
        const std::uint64_t bytes = draws ? (draws - 1) * step + sizeof(draw_indexed_arguments) : 0;
        return records_in(b, offset, bytes, where, "its draw records");
    }
    bool check(const draw_indexed_indirect_cmd& c) {
        if (!drawable(c.type)) return false;
        const buffer_info* b = storage(c.buffer, "draw_indexed_indirect");
        return b && indirect_records(*b, c.offset, c.draw_count, c.stride, "draw_indexed_indirect");
    }
    bool check(const draw_indexed_indirect_count_cmd& c) {
        if (!drawable(c.type)) return false;
        const buffer_info* b = storage(c.buffer, "draw_indexed_indirect_count");
        if (!b || !indirect_records(*b, c.offset, c.max_draws, c.stride, "draw_indexed_indirect_count")) return false;
        const buffer_info* n = storage(c.count_buffer, "draw_indexed_indirect_count");
        return n && records_in(*n, c.count_offset, 4, "draw_indexed_indirect_count", "its draw count");
    }
    bool check(const barrier_cmd& c) {
        if (c.before == 0 || c.after == 0 || (c.before & ~access::all) || (c.after & ~access::all))
            return fail(log_code::validate_barrier, "barrier from " + access::to_string(c.before) + " to " +
                                                        access::to_string(c.after) +
                                                        ": each side names one or more of access:: (barrier.hpp)");
        return true;
    }
    bool check(const copy_buffer_cmd& c) {
        const buffer_info* from = buffer(c.source, "copy_buffer");
        const buffer_info* to = from ? buffer(c.destination, "copy_buffer") : nullptr;
        if (!from || !to) return false;
        if (to->usage == buffer_usage::dynamic_discardable)
            return fail(log_code::validate_buffer_kind, "copy_buffer: buffer '" + to->name +
                                                            "' is dynamic_discardable; its regions are the CPU's to write");
        if (c.size == 0 || c.size % 4 != 0)
            return fail(log_code::validate_buffer_offset,
                        "copy_buffer: " + std::to_string(c.size) + " bytes; copies are whole 4-byte words, at least one");
        if (c.source.index == c.destination.index && c.source.generation == c.destination.generation &&
            c.source_offset < c.destination_offset + c.size && c.destination_offset < c.source_offset + c.size)
            return fail(log_code::validate_buffer_offset, "copy_buffer: the ranges of buffer '" + from->name + "' overlap");
        return records_in(*from, c.source_offset, c.size, "copy_buffer", "the bytes copied") &&
               records_in(*to, c.destination_offset, c.size, "copy_buffer", "the bytes written");
    }
    bool check(const copy_depth_cmd& c) {
        // The default target: depth32f, one sample, the limits' size.
        target_info t{v.limits_.default_width, v.limits_.default_height, 0.0f, true, true, {}, {}, 1, texture_format::depth32f};
        if (c.target.valid()) {
            if (!live(v.targets_, c.target, "copy_depth", "render target")) return false;
            t = *v.targets_.get(c.target);
        }
        if (!t.has_depth)
            return fail(log_code::validate_target_attachment, "copy_depth: the render target has no depth");
        if (t.depth_format != texture_format::depth32f || t.samples != 1)
            return fail(log_code::validate_target_attachment,
                        "copy_depth: the render target's depth is " + std::string(to_string(t.depth_format)) + " with " +
                            std::to_string(t.samples) + " sample(s); copies take depth32f with one sample");
        const buffer_info* b = storage(c.buffer, "copy_depth");
        return b && records_in(*b, c.offset, std::uint64_t(t.width) * t.height * 4, "copy_depth", "the depth copied");
    }
    bool check(const update_parameters_cmd& c) {
        if (!live(v.parameters_, c.parameters, "update_parameters", "parameter block")) return false;
        const parameters_info& p = *v.parameters_.get(c.parameters);
        if (c.data.size > 0 && c.data.size <= p.constants_size) return true;
        return fail(log_code::validate_parameters_mismatch, "update_parameters: " + std::to_string(c.data.size) +
                                                                " bytes for parameter block '" + p.name + "' of " +
                                                                std::to_string(p.constants_size));
    }
    bool check(const update_texture_cmd& c) {
        if (!live(v.textures_, c.texture, "update_texture", "texture")) return false;
        const texture_info& t = *v.textures_.get(c.texture);
        if (t.owned_by_target)
            return fail(log_code::validate_target_texture_owned,
                        "update_texture: the texture belongs to a render target; its passes draw it");
        if (t.mipmaps)
            return fail(log_code::validate_texture_data, "update_texture: texture '" + t.name +
                                                             "' has generated mipmaps, which an update of level 0 would leave stale");
        if (c.width == 0 || c.height == 0 || std::uint64_t(c.x) + c.width > t.width || std::uint64_t(c.y) + c.height > t.height)
            return fail(log_code::validate_texture_size, "update_texture: " + dims(c.width, c.height) + " at (" +
                                                             std::to_string(c.x) + ", " + std::to_string(c.y) +
                                                             ") does not lie inside texture '" + t.name + "' (" +
                                                             dims(t.width, t.height) + ")");
        const std::uint64_t bytes = std::uint64_t(c.width) * c.height * bytes_per_texel(t.format);
        if (c.data.size == bytes) return true;
        return fail(log_code::validate_texture_data, "update_texture: " + std::to_string(c.data.size) + " bytes of texels for " +
                                                         dims(c.width, c.height) + " " + std::string(to_string(t.format)) +
                                                         ", which needs " + std::to_string(bytes));
    }
    bool check(const fill_buffer_cmd& c) {
        const buffer_info* b = storage(c.buffer, "fill_buffer");
        if (!b) return false;
        const std::uint64_t size = c.size ? c.size : (c.offset <= b->size ? b->size - c.offset : 0);
        if (size % 4 != 0)
            return fail(log_code::validate_buffer_offset, "fill_buffer: " + std::to_string(size) + " bytes of buffer '" +
                                                              b->name + "' is not a multiple of 4");
        return records_in(*b, c.offset, size, "fill_buffer", "the bytes filled");
    }
    bool check(const begin_range_cmd&) {
        // A range binds everything it draws with.
        f.in_range = true;
        f.pipeline = false;
        f.program = nullptr;
        f.parameters = nullptr;
        f.index = f.instances = nullptr;
        return true;
    }
};

status validating_backend::run(const command_stream& stream, bool ends_frame) {
    checker ck{*this, stream, frame_, {}};
    bool copying = false;  // the first mistake starts a copy of the valid commands
    dispatch(stream, [&](const auto& c, std::size_t here, std::size_t next) {
        if (ck.in_scope(c) && ck.check(c)) {
            if (copying) valid_.append(stream, here, next);
            return;
        }
        if (!copying) {
            valid_.clear();
            valid_.append(stream, 0, here);
            copying = true;
        }
        // An end_pass with the pass's groups open: close them, then end it.
        if constexpr (std::is_same_v<std::remove_cvref_t<decltype(c)>, end_pass_cmd>) {
            if (frame_.in_pass) {
                for (; frame_.groups > frame_.groups_at_pass; --frame_.groups) valid_.debug_group_end({});
                valid_.end_pass({});
                frame_.in_pass = frame_.in_range = false;
            }
        }
    });
    if (ends_frame && (frame_.in_pass || frame_.groups > 0)) {
        if (!copying) {
            valid_.clear();
            valid_.append(stream);
            copying = true;
        }
        if (frame_.in_pass) {
            ck.fail(log_code::validate_stream_ends_inside_pass, "the frame's stream ends inside a pass; it is ended here");
            for (; frame_.groups > frame_.groups_at_pass; --frame_.groups) valid_.debug_group_end({});
            valid_.end_pass({});
        }
        if (frame_.groups > 0) {
            ck.fail(log_code::validate_debug_group_unbalanced,
                    "the frame's stream ends with " + std::to_string(frame_.groups) + " debug group(s) open; they are closed here");
            for (; frame_.groups > 0; --frame_.groups) valid_.debug_group_end({});
        }
    }
    if (ends_frame) frame_ = {};
    frame_open_ = !ends_frame;
    const command_stream& forwarded = copying ? valid_ : stream;
    status s = ends_frame ? inner_->execute(forwarded) : inner_->execute_part(forwarded);
    return ck.first.ok() ? s : ck.first;
}

}  // namespace

std::unique_ptr<backend> make_validating_backend(std::unique_ptr<backend> inner, const validation_limits& limits) {
    return std::make_unique<validating_backend>(std::move(inner), limits);
}

}  // namespace pace
