#include "pace/passes/pass_factory.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "pace/passes/clear_pass.hpp"

namespace pace {

namespace {

struct placed_target {
    render_target_handle handle;
    glm::uvec2 size{0};  // fixed; or
    float scale = 0.0f;  // a fraction of the frame that follows a resize
};

class factory {
public:
    factory(backend& b, const pass_factory_options& o) : backend_(b), options_(o) {}

    result<built_passes> build(const config::renderer_config& cfg) {
        for (const config::target_config& t : cfg.targets) {
            render_target_desc desc{.name = options_.name_prefix + t.name, .color_format = t.format};
            if (t.width == 0 && t.height == 0) {
                desc.scale = t.scale;  // follows the frame
            } else {
                desc.width = t.width ? t.width : scaled_side(options_.width, t.scale);
                desc.height = t.height ? t.height : scaled_side(options_.height, t.scale);
            }
            auto made = backend_.create_render_target(desc);
            if (!made) return fail(made.err());
            built_.targets.push_back(*made);
            targets_[t.name] = {*made, {desc.width, desc.height}, desc.scale};
        }
        // The world first, wherever it is in the list: the sky box and debug passes follow its camera.
        auto world = std::make_unique<default_pass>("world");
        built_.world = world.get();
        bool has_world = false;
        for (const config::pass_config& p : cfg.passes) {
            const std::string where = "pass '" + p.name + "' (line " + std::to_string(p.line) + ")";
            std::unique_ptr<render_pass> pass;
            if (p.type == config::pass_type::world) {
                if (has_world)
                    return fail(make_error(log_code::parse_error,
                                           where + ": a configuration has one world pass (the crowd's camera)"));
                has_world = true;
                pass = make_world(std::move(world), p);
            } else {
                auto made = make(p, where);
                if (!made) return fail(made.err());
                pass = std::move(*made);
            }
            pass->enabled = p.enabled;
            built_.passes.push_back(std::move(pass));
        }
        if (!has_world) return fail(make_error(log_code::parse_error, "the configuration needs a world pass (type \"world\")"));
        return std::move(built_);
    }

private:
    result<built_passes> fail(error e) {
        release(backend_, built_);
        return e;
    }

    render_target_handle place(render_pass& pass, const config::pass_config& p) {
        if (p.target.empty()) return {};
        const placed_target& t = targets_[p.target];
        pass.target_size = t.size;
        pass.target_scale = t.scale;
        return t.handle;
    }

    std::unique_ptr<render_pass> make_world(std::unique_ptr<default_pass> w, const config::pass_config& p) {
        w->target = place(*w, p);
        w->clear_color = options_.world_clear_color;
        if (p.clear_flags) w->clear_flags = *p.clear_flags;
        if (p.clear_color) w->clear_color = *p.clear_color;
        if (p.contexts) w->contexts = *p.contexts;
        return w;
    }

    // Keeps the first pass of a kind for built_passes' pointers.
    template <class T>
    std::unique_ptr<render_pass> keep(std::unique_ptr<T> pass, T*& first) {
        if (!first) first = pass.get();
        return pass;
    }

    result<std::unique_ptr<render_pass>> make(const config::pass_config& p, const std::string& where) {
        switch (p.type) {
            case config::pass_type::shadow_map: {
                if (built_.shadow)
                    return make_error(log_code::parse_error, where + ": a configuration has one shadow_map pass");
                auto shadow = shadow_map_pass::create(backend_, p.size.value_or(2048u),
                                                      {.direction = p.direction.value_or(options_.light_direction),
                                                       .centre = options_.light_centre,
                                                       .extent = options_.light_extent},
                                                      p.name);
                if (!shadow) return shadow.err();
                if (p.contexts) (*shadow)->contexts = *p.contexts;
                return keep(std::move(*shadow), built_.shadow);
            }
            case config::pass_type::sky_box: {
                const sky_box_pass::colors defaults;
                auto sky = sky_box_pass::create(backend_, built_.world->camera,
                                                {.zenith = p.zenith.value_or(defaults.zenith),
                                                 .horizon = p.horizon.value_or(defaults.horizon),
                                                 .ground = p.ground.value_or(defaults.ground)},
                                                p.name);
                if (!sky) return sky.err();
                (*sky)->target = place(**sky, p);
                if (p.clear_flags) (*sky)->clear_flags = *p.clear_flags;
                return keep(std::move(*sky), built_.sky);
            }
            case config::pass_type::hud: {
                auto hud = overlay_pass::create(backend_, p.name);
                if (!hud) return hud.err();
                (*hud)->target = place(**hud, p);
                return keep(std::move(*hud), built_.hud);
            }
            case config::pass_type::debug_bounds: {
                auto debug = debug_bounds_pass::create(backend_, built_.world->camera,
                                                       p.color.value_or(debug_bounds_pass::default_color), p.name);
                if (!debug) return debug.err();
                (*debug)->target = place(**debug, p);
                return keep(std::move(*debug), built_.debug);
            }
            case config::pass_type::post: {
                auto source = backend_.target_texture(targets_[p.source].handle);
                if (!source) return source.err();
                const post_process_pass::settings defaults;
                auto post = post_process_pass::create(backend_, *source,
                                                      {.exposure = p.exposure.value_or(defaults.exposure),
                                                       .glow_strength = p.glow_strength.value_or(defaults.glow_strength),
                                                       .glow_threshold = p.glow_threshold.value_or(defaults.glow_threshold),
                                                       .glow_step = p.glow_step.value_or(defaults.glow_step)},
                                                      p.name);
                if (!post) return post.err();
                (*post)->target = place(**post, p);
                return keep(std::move(*post), built_.post);
            }
            case config::pass_type::clear: {
                auto clear = std::make_unique<clear_pass>(p.name);
                clear->target = place(*clear, p);
                if (p.clear_flags) clear->clear_flags = *p.clear_flags;
                if (p.clear_color) clear->clear_color = *p.clear_color;
                return std::unique_ptr<render_pass>(std::move(clear));
            }
            case config::pass_type::world: break;  // made by build()
        }
        return make_error(log_code::parse_error, where + ": unknown pass type");
    }

    backend& backend_;
    const pass_factory_options& options_;
    std::map<std::string, placed_target> targets_;
    built_passes built_;
};

}  // namespace

result<built_passes> build_passes(backend& b, const config::renderer_config& cfg, const pass_factory_options& o) {
    return factory(b, o).build(cfg);
}

void release(backend& b, built_passes& built) {
    built.passes.clear();  // a shadow map's pass destroys its own target
    for (render_target_handle t : built.targets) (void)b.destroy(t);
    built = built_passes{};
}

}  // namespace pace
