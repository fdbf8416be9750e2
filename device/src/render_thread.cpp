#include "pace/device/render_thread.hpp"

#include "pace/device/backend_registry.hpp"

namespace pace {

render_thread_backend::render_thread_backend(std::uint32_t frames_in_flight)
    : frames_in_flight_(std::max(1u, frames_in_flight)) {
    thread_ = std::thread([this] { loop(); });
}

result<std::unique_ptr<backend>> render_thread_backend::create(factory make, std::uint32_t frames_in_flight) {
    std::unique_ptr<render_thread_backend> rt(new render_thread_backend(frames_in_flight));
    auto inner = rt->call([&] { return make(); });
    if (!inner) return inner.err();
    rt->inner_ = std::move(*inner);
    rt->name_ = std::string(rt->inner_->name());
    rt->device_ = rt->call([&] { return rt->inner_->device(); });
    rt->inner_latency_ = rt->call([&] { return rt->inner_->frame_latency(); });
    return std::unique_ptr<backend>(std::move(rt));
}

render_thread_backend::~render_thread_backend() {
    // Queued frames run first (the queue is in order); then the inner backend goes, on its thread.
    call([&] {
        inner_.reset();
        return 0;
    });
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void render_thread_backend::post(std::function<void()> task) const {
    {
        std::lock_guard lock(mutex_);
        tasks_.push_back(std::move(task));
    }
    wake_.notify_one();
}

void render_thread_backend::loop() {
    for (;;) {
        std::function<void()> task;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || !tasks_.empty(); });
            if (tasks_.empty()) return;
            task = std::move(tasks_.front());
            tasks_.pop_front();
        }
        task();
    }
}

status render_thread_backend::take_error() {
    std::lock_guard lock(mutex_);
    if (!frame_error_) return {};
    error e = std::move(*frame_error_);
    frame_error_.reset();
    return e;
}

status render_thread_backend::execute(const command_stream& stream) { return hand_over(stream, true); }

status render_thread_backend::execute_part(const command_stream& part) { return hand_over(part, false); }

status render_thread_backend::hand_over(const command_stream& stream, bool ends_frame) {
    command_stream* slot = nullptr;
    {
        // The bounded hand-off: with frames_in_flight frames (or max_parts_in_flight streams)
        // handed over, wait for the oldest to execute.
        profiler::zone wait(profiler_, stage::present);
        std::unique_lock lock(mutex_);
        done_.wait(lock, [&] {
            return (!ends_frame || frames_pending_ < frames_in_flight_) &&
                   (!free_.empty() || streams_.size() < max_parts_in_flight);
        });
        if (free_.empty()) free_.push_back(&streams_.emplace_back());
        slot = free_.back();
        free_.pop_back();
        if (ends_frame) ++frames_pending_;
    }
    {
        profiler::zone handing_over(profiler_, stage::submit);
        *slot = stream;  // a reused stream keeps its capacity: a copy, no allocation
        post([this, slot, ends_frame] {
            const double nested_before = thread_profiler_.current(stage::submit) + thread_profiler_.current(stage::present);
            const auto start = profiler::clock::now();
            inner_->set_profiler(&thread_profiler_);
            status s = ends_frame ? inner_->execute(*slot) : inner_->execute_part(*slot);
            inner_->set_profiler(nullptr);
            thread_profiler_.record(stage::execute, start, profiler::clock::now(),
                                    thread_profiler_.current(stage::submit) + thread_profiler_.current(stage::present) -
                                        nested_before);
            if (ends_frame) thread_profiler_.end_frame();
            std::vector<gpu_pass_time> times;
            if (ends_frame) times = inner_->gpu_times();
            std::lock_guard lock(mutex_);
            if (ends_frame) {
                gpu_times_ = std::move(times);
                --frames_pending_;
            }
            if (!s && !frame_error_) frame_error_ = s.err();
            free_.push_back(slot);
            done_.notify_all();
        });
    }
    return take_error();
}

void render_thread_backend::set_tracing(bool on) {
    call([&] {
        thread_profiler_.reset();
        thread_profiler_.set_tracing(on);
        return 0;
    });
}

std::vector<profiler::trace_event> render_thread_backend::trace_events() const {
    return call([&] { return thread_profiler_.events(); });
}

std::vector<gpu_pass_time> render_thread_backend::gpu_times() {
    std::lock_guard lock(mutex_);
    return gpu_times_;
}

status render_thread_backend::finish() {
    status s = call([&] { return inner_->finish(); });
    status earlier = take_error();
    return earlier ? s : earlier;
}

result<std::unique_ptr<backend>> make_render_thread_backend(std::string_view name, const backend_options& options,
                                                            std::uint32_t frames_in_flight) {
    if (backend_needs_main_thread(name, options))
        return make_error(log_code::invalid_argument,
                          "render thread: " + std::string(name) + " with context '" + options.context +
                              "' must be driven from the thread that made it (a window); use the serial pipeline");
    const std::string n(name);
    return render_thread_backend::create([n, options] { return make_backend(n, options); }, frames_in_flight);
}

}  // namespace pace
