// GPU time per pass from GL_TIMESTAMP queries. Each frame's queries are read back timer_frames
// frames later (gl_frames), and only if they are ready, so reading never stalls the CPU.
#include "gl_device.hpp"

namespace pace::gl {

void gl_device::begin_frame_timers() {
    gl_frames::timer_frame& f = frames.timers[frames.index % gl_frames::timer_frames];
    if (f.pending) {
        bool ready = true;
        for (auto& [name, q] : f.passes) {
            GLint available = 0;
            api.GetQueryObjectiv(q[1], GL_QUERY_RESULT_AVAILABLE, &available);
            ready = ready && available;
        }
        if (ready) {
            frames.latest_times.clear();
            for (auto& [name, q] : f.passes) {
                GLuint64 t0 = 0, t1 = 0;
                api.GetQueryObjectui64v(q[0], GL_QUERY_RESULT, &t0);
                api.GetQueryObjectui64v(q[1], GL_QUERY_RESULT, &t1);
                frames.latest_times.push_back({name, double(t1 - t0) * 1e-6});
            }
        }
    }
    for (auto& [name, q] : f.passes) frames.free_queries.insert(frames.free_queries.end(), q.begin(), q.end());
    f.passes.clear();
    f.pending = false;
}

void gl_device::pass_timer(const std::string& label, bool begin) {
    if (!options_.gpu_timers) return;
    gl_frames::timer_frame& f = frames.timers[frames.index % gl_frames::timer_frames];
    auto query = [&] {
        GLuint q = 0;
        if (!frames.free_queries.empty()) {
            q = frames.free_queries.back();
            frames.free_queries.pop_back();
        } else {
            api.CreateQueries(GL_TIMESTAMP, 1, &q);
        }
        return q;
    };
    if (begin) {
        f.passes.push_back({label, {query(), query()}});
        api.QueryCounter(f.passes.back().second[0], GL_TIMESTAMP);
    } else if (!f.passes.empty()) {
        api.QueryCounter(f.passes.back().second[1], GL_TIMESTAMP);
    }
}

void gl_device::end_frame_timers() { frames.timers[frames.index % gl_frames::timer_frames].pending = !frames.timers[frames.index % gl_frames::timer_frames].passes.empty(); }

}  // namespace pace::gl
