#include "pace/capture/capturing_backend.hpp"

#include <algorithm>
#include <cstring>
#include <set>

#include "pace/frame/render_queue.hpp"

namespace pace::capture {

namespace {

template <class H>
captured_handle as_captured(H h) {
    return {h.index, h.generation};
}

}  // namespace

capturing_backend::capturing_backend(std::unique_ptr<backend> inner, std::uint64_t frame, std::uint32_t width,
                                     std::uint32_t height)
    : inner_(std::move(inner)), name_(inner_->name()), device_(inner_->device()), frame_target_(frame) {
    capture_.width = width;
    capture_.height = height;
    capture_.backend = name_;
    capture_.device = device_.name;
}

void capturing_backend::add(int p, captured_handle h, resource_desc d) {
    const std::uint64_t order = next_order_++;
    order_of_[{p, h.index, h.generation}] = order;
    live_.emplace(order, resource{h, std::move(d)});
}

void capturing_backend::remove(int p, captured_handle h) {
    auto it = order_of_.find({p, h.index, h.generation});
    if (it == order_of_.end()) return;
    live_.erase(it->second);
    order_of_.erase(it);
}

result<buffer_handle> capturing_backend::create_buffer(const buffer_desc& d) {
    auto made = inner_->create_buffer(d);
    if (!made) return made;
    auto size = checked_size(d);
    buffer_record r{.name = d.name, .kind = d.kind, .usage = d.usage};
    r.bytes.assign(size ? std::size_t(*size) : d.initial_data.size(), std::byte{0});
    std::copy_n(d.initial_data.begin(), std::min(d.initial_data.size(), r.bytes.size()), r.bytes.begin());
    add(buffer_pool, as_captured(*made), std::move(r));
    return made;
}

result<texture_handle> capturing_backend::create_texture(const texture_desc& d) {
    auto made = inner_->create_texture(d);
    if (!made) return made;
    add(texture_pool, as_captured(*made),
        texture_record{.name = d.name, .width = d.width, .height = d.height, .format = d.format,
                       .generate_mipmaps = d.generate_mipmaps, .pixels = {d.pixels.begin(), d.pixels.end()}});
    return made;
}

result<pipeline_handle> capturing_backend::create_pipeline(const pipeline_desc& d) {
    auto made = inner_->create_pipeline(d);
    if (made) add(pipeline_pool, as_captured(*made), d);
    return made;
}

result<pipeline_handle> capturing_backend::create_compute_pipeline(const compute_pipeline_desc& d) {
    auto made = inner_->create_compute_pipeline(d);
    if (made) add(pipeline_pool, as_captured(*made), d);
    return made;
}

// A capture replays on a backend made afresh, which knows the built-in programs only: a frame
// drawn with an application's program replays once the application makes it there too.
status capturing_backend::create_program(const program_desc& d) { return inner_->create_program(d); }
result<vertex_format> capturing_backend::pipeline_vertex_format(pipeline_handle h) { return inner_->pipeline_vertex_format(h); }
result<program_contract> capturing_backend::describe_program(const std::string& program) {
    return inner_->describe_program(program);
}

result<parameter_block_handle> capturing_backend::create_parameter_block(const parameter_block_desc& d) {
    auto made = inner_->create_parameter_block(d);
    if (!made) return made;
    parameter_block_record r{.name = d.name, .constants = d.constants};
    for (const texture_binding& t : d.textures) r.textures.push_back({as_captured(t.texture), t.sampler});
    add(parameter_block_pool, as_captured(*made), std::move(r));
    return made;
}

result<render_target_handle> capturing_backend::create_render_target(const render_target_desc& d) {
    auto made = inner_->create_render_target(d);
    if (!made) return made;
    // A capture holds one frame, so a scaled target is kept at the size it has (and follows a resize).
    render_target_desc fixed = d;
    const extent2d e = target_extent(d, {capture_.width, capture_.height});
    fixed.width = e.width, fixed.height = e.height, fixed.scale = 0.0f;
    add(render_target_pool, as_captured(*made), fixed);
    if (d.scale > 0.0f) scaled_[{render_target_pool, made->index, made->generation}] = d.scale;
    return made;
}

extent2d capturing_backend::default_target_size() const { return inner_->default_target_size(); }

status capturing_backend::resize(std::uint32_t width, std::uint32_t height) {
    status s = inner_->resize(width, height);
    if (!s) return s;
    capture_.width = width, capture_.height = height;
    for (auto& [order, r] : live_)
        if (auto* t = std::get_if<render_target_desc>(&r.desc))
            if (auto it = scaled_.find({render_target_pool, r.handle.index, r.handle.generation}); it != scaled_.end())
                t->width = scaled_side(width, it->second), t->height = scaled_side(height, it->second);
    return s;
}

template <class H>
status capturing_backend::forget(int pool, H h) {
    status s = inner_->destroy(h);
    if (s) remove(pool, as_captured(h));
    return s;
}

status capturing_backend::destroy(buffer_handle h) {
    mapped_.erase({buffer_pool, h.index, h.generation});
    return forget(buffer_pool, h);
}
status capturing_backend::destroy(texture_handle h) { return forget(texture_pool, h); }
status capturing_backend::destroy(pipeline_handle h) { return forget(pipeline_pool, h); }
status capturing_backend::destroy(parameter_block_handle h) { return forget(parameter_block_pool, h); }
status capturing_backend::destroy(render_target_handle h) {
    status s = forget(render_target_pool, h);
    if (!s) return s;
    scaled_.erase({render_target_pool, h.index, h.generation});
    // Its textures go with it.
    std::vector<captured_handle> owned;
    for (const auto& [order, r] : live_)
        if (const auto* t = std::get_if<target_texture_record>(&r.desc); t && t->target == as_captured(h))
            owned.push_back(r.handle);
    for (captured_handle t : owned) remove(texture_pool, t);
    return s;
}

result<texture_handle> capturing_backend::target_texture(render_target_handle target) {
    auto made = inner_->target_texture(target);
    if (made && !order_of_.count({texture_pool, made->index, made->generation}))
        add(texture_pool, as_captured(*made), target_texture_record{as_captured(target), false});
    return made;
}

result<texture_handle> capturing_backend::target_depth_texture(render_target_handle target) {
    auto made = inner_->target_depth_texture(target);
    if (made && !order_of_.count({texture_pool, made->index, made->generation}))
        add(texture_pool, as_captured(*made), target_texture_record{as_captured(target), true});
    return made;
}

status capturing_backend::update_buffer(buffer_handle h, std::uint64_t offset, std::span<const std::byte> bytes) {
    status s = inner_->update_buffer(h, offset, bytes);
    if (!s) return s;
    if (auto it = order_of_.find({buffer_pool, h.index, h.generation}); it != order_of_.end()) {
        auto& b = std::get<buffer_record>(live_.at(it->second).desc);
        if (offset <= b.bytes.size() && bytes.size() <= b.bytes.size() - offset)
            std::memcpy(b.bytes.data() + offset, bytes.data(), bytes.size());
    }
    return s;
}

result<std::span<std::byte>> capturing_backend::map_buffer(buffer_handle h) {
    auto m = inner_->map_buffer(h);
    if (m) mapped_[{buffer_pool, h.index, h.generation}] = *m;
    return m;
}

// A mapped buffer's bytes reach the device without a call or a command: when the captured frame
// runs, the instances its draws read are taken from the memory, as the frame wrote them.
void capturing_backend::take_mapped(const command_stream& s) {
    buffer_handle bound;
    std::uint64_t base = 0;
    dispatch(s, [&](const auto& c) {
        using C = std::remove_cvref_t<decltype(c)>;
        if constexpr (std::is_same_v<C, bind_instances_cmd>) {
            bound = c.buffer;
            base = c.offset;
        } else if constexpr (std::is_same_v<C, draw_indexed_cmd>) {
            const key k{buffer_pool, bound.index, bound.generation};
            auto m = mapped_.find(k);
            auto it = order_of_.find(k);
            if (m == mapped_.end() || it == order_of_.end()) return;
            auto& b = std::get<buffer_record>(live_.at(it->second).desc);
            const std::uint64_t from = base + std::uint64_t(c.first_instance) * instance_stride;
            const std::uint64_t bytes = std::uint64_t(c.instance_count) * instance_stride;
            const std::uint64_t size = std::min<std::uint64_t>(b.bytes.size(), m->second.size());
            if (from <= size && bytes <= size - from) std::memcpy(b.bytes.data() + from, m->second.data() + from, bytes);
        }
    });
}

// What GPU work wrote into storage buffers reaches no call or command either: as the captured
// frame starts, each storage buffer's bytes are read back from the device (where it has any).
void capturing_backend::take_storage() {
    for (auto& [order, r] : live_) {
        auto* b = std::get_if<buffer_record>(&r.desc);
        if (!b || b->kind != buffer_kind::storage) continue;
        if (auto bytes = inner_->read_buffer({r.handle.index, r.handle.generation}, 0, 0); bytes && bytes->size() == b->bytes.size())
            b->bytes = std::move(*bytes);
    }
}

result<std::vector<std::byte>> capturing_backend::read_buffer(buffer_handle h, std::uint64_t offset, std::uint64_t size) {
    return inner_->read_buffer(h, offset, size);
}
status capturing_backend::read_buffer_into(buffer_handle h, std::uint64_t offset, std::span<std::byte> into) {
    return inner_->read_buffer_into(h, offset, into);
}
status capturing_backend::read_pixels_into(render_target_handle target, image_rgba8& into) {
    return inner_->read_pixels_into(target, into);
}
backend_counters capturing_backend::counters() const { return inner_->counters(); }
std::vector<named_count> capturing_backend::details() const { return inner_->details(); }
status capturing_backend::finish() { return inner_->finish(); }
std::vector<gpu_pass_time> capturing_backend::gpu_times() { return inner_->gpu_times(); }

// A buffer's copy follows the stream's updates too, so a buffer a later frame no longer
// rewrites is captured as the earlier frames left it.
void capturing_backend::apply_updates(const command_stream& s) {
    dispatch(s, [&](const auto& c) {
        if constexpr (std::is_same_v<std::remove_cvref_t<decltype(c)>, update_buffer_cmd>) {
            auto it = order_of_.find({buffer_pool, c.buffer.index, c.buffer.generation});
            if (it == order_of_.end()) return;
            auto& b = std::get<buffer_record>(live_.at(it->second).desc);
            const std::span<const std::byte> bytes = s.data(c.data);
            if (c.offset <= b.bytes.size() && bytes.size() <= b.bytes.size() - c.offset)
                std::memcpy(b.bytes.data() + c.offset, bytes.data(), bytes.size());
        }
    });
}

// Takes the resources the frame uses, as they were at its start (its own updates are not applied
// yet): those its stream names, the textures its parameter blocks sample, and the render targets
// those textures belong to.
void capturing_backend::take_used() {
    std::set<key> used;
    dispatch(capture_.stream, [&](auto c) {
        visit_fields(c, [&](const char*, const auto& v) {
            using V = std::remove_cvref_t<decltype(v)>;
            if constexpr (pool_of_handle<V>() >= 0) used.insert({pool_of_handle<V>(), v.index, v.generation});
        });
    });
    // Later resources name earlier ones only, so one walk from the newest back finds them all.
    std::vector<const resource*> taken;
    for (auto it = live_.rbegin(); it != live_.rend(); ++it) {
        const resource& r = it->second;
        if (!used.count({pool_of(r.desc), r.handle.index, r.handle.generation})) continue;
        taken.push_back(&r);
        if (const auto* p = std::get_if<parameter_block_record>(&r.desc))
            for (const parameter_texture& t : p->textures) used.insert({texture_pool, t.texture.index, t.texture.generation});
        if (const auto* t = std::get_if<target_texture_record>(&r.desc))
            used.insert({render_target_pool, t->target.index, t->target.generation});
    }
    capture_.resources.clear();
    for (auto it = taken.rbegin(); it != taken.rend(); ++it) capture_.resources.push_back(**it);
    // A target the frame samples but an earlier frame drew (an impostor atlas) is captured as
    // a resource, not its pixels: a replay draws with it cleared. Say so.
    std::set<std::pair<std::uint32_t, std::uint32_t>> drawn;
    dispatch(capture_.stream, [&](const auto& c) {
        if constexpr (std::is_same_v<std::decay_t<decltype(c)>, begin_pass_cmd>) drawn.insert({c.target.index, c.target.generation});
    });
    for (const resource* r : taken)
        if (const auto* t = std::get_if<target_texture_record>(&r->desc); t && !drawn.count({t->target.index, t->target.generation}))
            log(log_level::warning, log_code::invalid_argument,
                "capture: frame " + std::to_string(frame_target_) + " samples a render target (" +
                    std::to_string(t->target.index) + ":" + std::to_string(t->target.generation) +
                    ") that an earlier frame drew; its pixels are not in the capture, so a replay samples it cleared");
}

status capturing_backend::run(const command_stream& s, bool ends_frame) {
    const bool taking = !done_ && frame_ == frame_target_;
    if (taking) {
        if (capture_.stream.empty()) take_storage();  // the frame's first part: nothing of it ran yet
        capture_.stream.append(s);
        take_mapped(s);
    }
    status st = ends_frame ? inner_->execute(s) : inner_->execute_part(s);
    // Earlier frames' updates only: the captured frame's own stream makes its updates again.
    if (!done_ && !taking) apply_updates(s);
    if (ends_frame) {
        if (taking) {
            take_used();
            done_ = true;
        }
        ++frame_;
    }
    return st;
}

status capturing_backend::execute(const command_stream& stream) { return run(stream, true); }
status capturing_backend::execute_part(const command_stream& part) { return run(part, false); }

}  // namespace pace::capture
