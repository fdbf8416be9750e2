#include "pace/capture/replay.hpp"

#include <type_traits>

namespace pace::capture {

namespace {

// No pool hands out this index, so a handle mapped to it is reported as invalid.
constexpr std::uint32_t unheld_index = 0xffffffffu;

}  // namespace

template <class H>
H replayer::mapped(int pool, captured_handle h) const {
    if (h.generation == 0) return H{};  // the invalid handle (for targets: the default target)
    auto it = map_.find({pool, h.index, h.generation});
    if (it == map_.end()) return H{unheld_index, 1};
    return H{it->second.first, it->second.second};
}

status replayer::make(const resource& r) {
    auto keep = [&](int pool, auto made) -> status {
        if (!made) return made.err();
        map_[{pool, r.handle.index, r.handle.generation}] = {made->index, made->generation};
        made_.push_back({pool, made->index, made->generation});
        return {};
    };
    return std::visit(
        [&](const auto& d) -> status {
            using D = std::remove_cvref_t<decltype(d)>;
            if constexpr (std::is_same_v<D, buffer_record>) {
                return keep(buffer_pool, backend_.create_buffer({.name = d.name, .kind = d.kind, .usage = d.usage,
                                                             .size = d.bytes.size(), .initial_data = d.bytes}));
            } else if constexpr (std::is_same_v<D, texture_record>) {
                return keep(texture_pool, backend_.create_texture({.name = d.name, .width = d.width, .height = d.height,
                                                               .format = d.format, .generate_mipmaps = d.generate_mipmaps,
                                                               .pixels = d.pixels}));
            } else if constexpr (std::is_same_v<D, pipeline_desc>) {
                return keep(pipeline_pool, backend_.create_pipeline(d));
            } else if constexpr (std::is_same_v<D, compute_pipeline_desc>) {
                return keep(pipeline_pool, backend_.create_compute_pipeline(d));
            } else if constexpr (std::is_same_v<D, parameter_block_record>) {
                parameter_block_desc p{.name = d.name, .constants = d.constants};
                for (const parameter_texture& t : d.textures)
                    p.textures.push_back({mapped<texture_handle>(texture_pool, t.texture), t.sampler});
                return keep(parameter_block_pool, backend_.create_parameter_block(p));
            } else if constexpr (std::is_same_v<D, render_target_desc>) {
                return keep(render_target_pool, backend_.create_render_target(d));
            } else {
                static_assert(std::is_same_v<D, target_texture_record>);
                const auto target = mapped<render_target_handle>(render_target_pool, d.target);
                auto t = d.depth ? backend_.target_depth_texture(target) : backend_.target_texture(target);
                if (!t) return t.err();
                // Owned by its target: recorded for the stream's handles, not destroyed on its own.
                map_[{texture_pool, r.handle.index, r.handle.generation}] = {t->index, t->generation};
                return {};
            }
        },
        r.desc);
}

void replayer::rewrite(const command_stream& from) {
    dispatch(from, [&](auto c) {
        visit_fields(c, [&](const char*, auto& v) {
            using V = std::remove_cvref_t<decltype(v)>;
            if constexpr (std::is_same_v<V, blob>) v = stream_.add_data(from.data(v));
            else if constexpr (pool_of_handle<V>() >= 0) v = mapped<V>(pool_of_handle<V>(), {v.index, v.generation});
        });
        stream_.push(c);
    });
}

result<std::unique_ptr<replayer>> replayer::create(backend& b, const frame_capture& c) {
    std::unique_ptr<replayer> r(new replayer(b));
    for (std::size_t i = 0; i < c.resources.size(); ++i)
        if (status s = r->make(c.resources[i]); !s)
            return make_error(s.err().code, "resource " + std::to_string(i) + " (" + std::string(kind_name(c.resources[i].desc)) +
                                                "): " + s.err().message);
    r->rewrite(c.stream);
    return r;
}

replayer::~replayer() {
    (void)backend_.finish();
    for (auto it = made_.rbegin(); it != made_.rend(); ++it) {
        switch (it->pool) {
            case buffer_pool: (void)backend_.destroy(buffer_handle{it->index, it->generation}); break;
            case texture_pool: (void)backend_.destroy(texture_handle{it->index, it->generation}); break;
            case pipeline_pool: (void)backend_.destroy(pipeline_handle{it->index, it->generation}); break;
            case parameter_block_pool: (void)backend_.destroy(parameter_block_handle{it->index, it->generation}); break;
            case render_target_pool: (void)backend_.destroy(render_target_handle{it->index, it->generation}); break;
        }
    }
}

}  // namespace pace::capture
