// GPU time per pass from GL_TIMESTAMP queries. Each frame's queries are read back
// timer_frames frames later, and only if they are ready, so reading never stalls the CPU.
#include "gl_device.hpp"

namespace pace::gl {

void gl_device::begin_frame_timers() {
    timer_frame& f = timers_[frame_index_ % timer_frames];
    if (f.pending) {
        bool ready = true;
        for (auto& [name, q] : f.passes) {
            GLint available = 0;
            gl_.GetQueryObjectiv(q[1], GL_QUERY_RESULT_AVAILABLE, &available);
            ready = ready && available;
        }
        if (ready) {
            latest_times_.clear();
            for (auto& [name, q] : f.passes) {
                GLuint64 t0 = 0, t1 = 0;
                gl_.GetQueryObjectui64v(q[0], GL_QUERY_RESULT, &t0);
                gl_.GetQueryObjectui64v(q[1], GL_QUERY_RESULT, &t1);
                latest_times_.push_back({name, double(t1 - t0) * 1e-6});
            }
        }
    }
    for (auto& [name, q] : f.passes) free_queries_.insert(free_queries_.end(), q.begin(), q.end());
    f.passes.clear();
    f.pending = false;
}

void gl_device::pass_timer(const std::string& label, bool begin) {
    if (!options_.gpu_timers) return;
    timer_frame& f = timers_[frame_index_ % timer_frames];
    auto query = [&] {
        GLuint q = 0;
        if (!free_queries_.empty()) {
            q = free_queries_.back();
            free_queries_.pop_back();
        } else {
            gl_.CreateQueries(GL_TIMESTAMP, 1, &q);
        }
        return q;
    };
    if (begin) {
        f.passes.push_back({label, {query(), query()}});
        gl_.QueryCounter(f.passes.back().second[0], GL_TIMESTAMP);
    } else if (!f.passes.empty()) {
        gl_.QueryCounter(f.passes.back().second[1], GL_TIMESTAMP);
    }
}

void gl_device::end_frame_timers() { timers_[frame_index_ % timer_frames].pending = !timers_[frame_index_ % timer_frames].passes.empty(); }

}  // namespace pace::gl
