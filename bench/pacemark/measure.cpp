#include "measure.hpp"

#include "pace/device/backend_registry.hpp"
#include "pace/capture/capturing_backend.hpp"
#include "pace/gl/gl_backend.hpp"
#include "pace/vk/vk_backend.hpp"
#include "pace/device/render_thread.hpp"
#include "pace/base/resident_memory.hpp"

namespace pace::pacemark {

result<std::unique_ptr<backend>> make_pace_backend(const options& o, std::string_view name, const backend_options& bo) {
    return o.pipeline == "threaded" ? make_render_thread_backend(name, bo) : make_backend(name, bo);
}

sort_algorithm sort_from(const options& o) {
    return o.sort == "std" ? sort_algorithm::std_sort : o.sort == "tbb" ? sort_algorithm::tbb_sort : sort_algorithm::radix;
}

void configure(renderer& r, const options& o) {
    r.set_threads(o.threads);
    r.set_intermediary_submission(o.intermediary);
    r.set_sort(sort_from(o));
    r.set_culling(o.culling == "gpu" ? culling_mode::gpu : culling_mode::cpu);
    r.set_occlusion(o.occlusion);
}

result<session> open_session(const options& o) {
    backend_options bo{.width = o.width, .height = o.height, .context = o.context, .device = o.device,
                       .validate = o.validate, .gpu_timers = o.gpu_timers};
    auto made = make_pace_backend(o, o.backend, bo);
    if (!made) return made.err();
    session out{std::move(*made), nullptr};
    if (!o.capture.empty()) {
        // Outermost, so it sees what the renderer asks for; the last frame is the one taken.
        // It takes no frame until the scene is made (capture_after, below).
        auto layer = std::make_unique<capture::capturing_backend>(std::move(out.b), std::uint64_t(-1), o.width, o.height);
        out.capture = layer.get();
        out.b = std::move(layer);
    }
    scene_config sc{.instances = o.instances, .width = o.width, .height = o.height, .mesh_path = o.mesh,
                    .showcase = o.scene == "showcase", .crowd_scene = o.scene == "crowd", .orbit = o.orbit,
                    .lod = o.lod, .lod_pixels = o.lod_pixels, .impostor_views = o.impostor_views,
                    .impostor_elevations = o.impostor_elevations, .animation = o.animation,
                    .show_skeleton = o.show_skeleton, .bake_rate = o.bake_rate, .buildings = o.buildings};
    sc.metallic_roughness = o.shading == "pbr";
    sc.crowd = o.resubmit ? submission::every_frame : o.precompiled ? submission::precompiled : submission::once;
    if (!o.config.empty()) {
        auto cfg = config::load_renderer_config(o.config);
        if (!cfg) return cfg.err();
        sc.passes = std::move(*cfg);
    }
    auto created = scene::create(*out.b, sc);
    if (!created) return created.err();
    out.s = std::move(*created);
    // The scene may have executed frames while it loaded (the crowd bakes its impostors):
    // capture the run's last frame counted from here.
    if (out.capture) out.capture->capture_after(std::uint64_t(o.warmup) + o.frames - 1);
    if (crowd* c = out.s->get_crowd()) {
        c->frozen = o.freeze;
        c->agents().show_levels = o.lod_colors;
        out.crowd_keys = std::make_unique<crowd_controls>(*c);
        void* window = gl::glfw_window(*out.b);
        out.crowd_keys->attach(window ? window : vk::glfw_window(*out.b));
    }
    if (showcase* sc = out.s->get_showcase()) {
        out.controls = std::make_unique<showcase_controls>(*sc, o.config);
        void* window = gl::glfw_window(*out.b);
        out.controls->attach(window ? window : vk::glfw_window(*out.b));
    }
    return out;
}

// An unknown backend or context is a bad command line; a device that fails is not.
int open_failure_code(const error& e) {
    return e.code == log_code::unknown_backend || e.code == log_code::invalid_argument ? 2 : 1;
}

result<measurement> measure(session& ses, const options& o, bool trace, const std::function<void(std::uint32_t)>& tick) {
    backend& b = *ses.b;
    renderer& r = ses.s->renderer();
    configure(r, o);
    r.profiler().set_tracing(trace);
    // Every measured frame counts in the medians; the window only bounds longer runs.
    r.profiler().set_frame_capacity(std::max<std::size_t>(o.frames, profiler::default_frame_capacity));

    measurement m;
    m.main_thread = std::this_thread::get_id();
    render_thread_backend* render_thread = nullptr;  // under the capture layer, when there is one
    for (backend* at = &b; at && !render_thread; at = at->wrapped()) render_thread = dynamic_cast<render_thread_backend*>(at);
    const auto wall_start = profiler::clock::now();
    const std::uint32_t total = o.warmup + o.frames;
    // What rendering adds to what the scene holds: the peak counts from here.
    const bool peak_reset = reset_peak_resident_memory();
    m.result.resident_before_kib = resident_memory_kib();
    for (std::uint32_t f = 0; f < total; ++f) {
        if (f == o.warmup) {
            r.profiler().reset();
            if (render_thread && trace) render_thread->set_tracing(true);  // after the warm-up frames executed
            m.epoch = profiler::clock::now();
            // Backend counters are reported per measured frame: snapshot them as measuring begins.
            m.result.details_before = b.details();
        }
        if (ses.controls && !ses.controls->step()) break;  // Esc, or the window closed
        if (ses.crowd_keys && !ses.crowd_keys->step()) break;
        ses.s->set_frame(f);
        if (status st = r.render(); !st) return make_error(st.err().code, "frame " + std::to_string(f) + ": " + st.err().message);
        // GPU timings arrive a few frames late; each frame records the latest available.
        double gpu_ms = 0;
        const std::vector<gpu_pass_time> passes = b.gpu_times();
        for (const gpu_pass_time& t : passes) gpu_ms += t.ms;
        r.profiler().add_to_last(stage::gpu, gpu_ms);
        if (trace && f >= o.warmup) m.gpu.push_back({f - o.warmup, passes});
        if (tick) tick(f + 1);
    }
    if (status st = b.finish(); !st) return st.err();

    run_result& res = m.result;
    res.opts = o;
    res.backend = std::string(b.name());
    res.device = b.device();
    res.visible_instances = r.stats().visible_instances;
    res.culled_instances = r.stats().culled_instances;
    res.occluded_instances = r.stats().occluded_instances;
    res.gpu_sets = r.stats().gpu_sets;
    res.gpu_counts_frame = r.stats().gpu_counts_frame;
    res.jobs = r.stats().jobs;
    const auto& lod = r.stats().lod_instances;
    std::size_t used = 1;
    for (std::size_t l = 0; l < lod.size(); ++l)
        if (lod[l]) used = l + 1;
    res.lod_instances.assign(lod.begin(), lod.begin() + std::ptrdiff_t(std::max(used, ses.s->lod_levels())));
    res.counts = r.last_stream().counts();
    res.stream_hash = r.last_stream().hash();
    res.frame_hash = r.frame_hash();
    res.threads = r.threads();
    res.parts = r.stats().parts;
    res.frame_ms = summarize(r.profiler().samples(stage::frame));
    for (std::size_t st = 0; st < stage_count; ++st)
        res.stage_median_ms[st] = summarize(r.profiler().samples(static_cast<stage>(st))).median;
    res.details_after = b.details();
    res.wall_s = std::chrono::duration<double>(profiler::clock::now() - wall_start).count();
    res.resident_peak_kib = peak_reset ? peak_resident_memory_kib() : 0;
    if (trace) {
        // The render thread's events first: GPU passes are placed where each frame began executing.
        if (render_thread) m.events = render_thread->trace_events();
        const std::vector<profiler::trace_event>& own = r.profiler().events();
        m.events.insert(m.events.end(), own.begin(), own.end());
    }
    return m;
}

}  // namespace pace::pacemark
