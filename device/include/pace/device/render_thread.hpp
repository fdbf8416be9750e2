/// \file
/// The render thread (thesis 3.3.4): a backend that lives on a thread of its own. The inner
/// backend is created there, so a GL context is current on that thread only, and every call is
/// carried out there in the order it was made. execute() hands the frame's stream over and
/// returns at once, so the application builds frame N+1 while frame N executes; at most
/// `frames_in_flight` frames are handed over and not yet executed, and execute() waits for one
/// to finish beyond that (the bounded hand-off). execute_part() hands over part of a frame (the
/// intermediary submission) the same way, so the thread starts on it while the rest is built;
/// at most max_parts_in_flight parts wait. Every other call waits for the thread to carry it
/// out, after everything handed over before it, so results are those of the serial pipeline.
#pragma once

#include <condition_variable>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include "pace/device/backend.hpp"

namespace pace {

/// Any backend on a thread of its own, its frames handed over without waiting.
class render_thread_backend final : public backend {
public:
    /// Makes the inner backend, on the render thread.
    using factory = std::function<result<std::unique_ptr<backend>>()>;
    /// Frames handed over and not yet executed, at most, by default.
    static constexpr std::uint32_t default_frames_in_flight = 2;
    /// Parts of one frame (execute_part) queued at most before the caller waits.
    static constexpr std::size_t max_parts_in_flight = 16;

    /// Starts the thread and creates the inner backend on it; its error if it cannot be made.
    static result<std::unique_ptr<backend>> create(factory make, std::uint32_t frames_in_flight = default_frames_in_flight);
    ~render_thread_backend() override;  ///< executes what was handed over, destroys the inner backend there

    std::string_view name() const override { return name_; }
    /// The inner backend's device.
    device_info device() const override { return device_; }
    /// The inner backend's, plus the frames handed over and not yet executed.
    std::uint32_t frame_latency() const override { return inner_latency_ + frames_in_flight_; }

    /// Every call of backend_api.inc's PACE_BACKEND_CALLS, carried out on the render thread.
#define PACE_FORWARD_CALL(ret, fn, params, args, qual) \
    ret fn params qual override { return call([&] { return inner_->fn args; }); }
    PACE_BACKEND_CALLS(PACE_FORWARD_CALL)
#undef PACE_FORWARD_CALL

    /// Copies the stream and queues it. Returns the first error of a frame executed since the
    /// previous execute() or finish() (so an error shows one or two frames late).
    status execute(const command_stream& stream) override;
    /// Copies the part and queues it; the frame goes on in the next part or execute().
    status execute_part(const command_stream& part) override;
    /// Waits for every frame handed over, then for the device; returns their first error.
    status finish() override;

    /// The times the inner backend gave after the latest frame it executed: no wait.
    std::vector<gpu_pass_time> gpu_times() override;

    /// Frames handed over and not yet executed, at most.
    std::uint32_t frames_in_flight() const { return frames_in_flight_; }

    /// The render thread's own timeline, for traces: each handed-over piece's execute, with the
    /// inner backend's submit and present/wait inside it, as events on the render thread. Turning
    /// tracing on (or off) clears what was kept, after everything handed over so far.
    void set_tracing(bool on);
    /// The events recorded on the render thread since tracing was turned on.
    std::vector<profiler::trace_event> trace_events() const;

private:
    explicit render_thread_backend(std::uint32_t frames_in_flight);
    void loop();
    void post(std::function<void()> task) const;
    status take_error();
    status hand_over(const command_stream& stream, bool ends_frame);

    /// Carries out f on the render thread and waits for its result.
    template <class F>
    auto call(F&& f) const -> decltype(f()) {
        /// On the heap: GCC 12 misreads a result<image_rgba8> moved out of a std::optional here.
        std::unique_ptr<decltype(f())> out;
        post([&] {
            auto r = std::make_unique<decltype(f())>(f());
            std::lock_guard lock(mutex_);
            out = std::move(r);
            done_.notify_all();
        });
        std::unique_lock lock(mutex_);
        done_.wait(lock, [&] { return out != nullptr; });
        return std::move(*out);
    }

    std::unique_ptr<backend> inner_;  ///< created, used and destroyed on the render thread only
    std::string name_;
    device_info device_;
    std::uint32_t inner_latency_ = 0;

    std::uint32_t frames_in_flight_;
    std::uint32_t frames_pending_ = 0;     ///< frames handed over, not yet executed
    std::deque<command_stream> streams_;   ///< grown on demand up to max_parts_in_flight, reused
    std::vector<command_stream*> free_;    ///< streams not handed over
    std::optional<error> frame_error_;     ///< the first error of a frame executed on the thread
    std::vector<gpu_pass_time> gpu_times_; ///< read on the thread after each frame
    profiler thread_profiler_;             ///< used on the render thread only

    mutable std::mutex mutex_;
    mutable std::condition_variable wake_;  ///< the thread: a task is queued, or stop
    mutable std::condition_variable done_;  ///< the application: a call returned, a stream came free
    mutable std::deque<std::function<void()>> tasks_;
    bool stop_ = false;
    std::thread thread_;
};

/// make_backend(name, options) on a render thread.
result<std::unique_ptr<backend>> make_render_thread_backend(std::string_view name, const backend_options& options,
                                                            std::uint32_t frames_in_flight =
                                                                render_thread_backend::default_frames_in_flight);

}  // namespace pace
