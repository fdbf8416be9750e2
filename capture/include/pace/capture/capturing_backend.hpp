/// \file
/// The capturing layer: a backend wrapped around any other that keeps a copy of every resource made
/// through it (a buffer's bytes follow its updates, in calls and in streams) and, when the chosen
/// frame runs, takes its stream, whole (intermediary parts joined), and the resources it uses as
/// they were at its start. Everything is forwarded unchanged. Put it outermost (around the
/// validating layer or the render thread), so it sees the calls the application makes.
#pragma once

#include <map>
#include <memory>
#include <tuple>

#include "pace/device/backend.hpp"
#include "pace/capture/capture.hpp"

namespace pace::capture {

/// A layer around any backend that records every call and the next frame for replay.
class capturing_backend final : public backend {
public:
    /// Captures the frame of index `frame` (0 is the first executed), whose default target is
    /// width x height.
    capturing_backend(std::unique_ptr<backend> inner, std::uint64_t frame, std::uint32_t width, std::uint32_t height);
    /// Captures instead the frame `later` frames after those executed so far: a scene that
    /// renders while it loads (an impostor bake) executes frames of its own first.
    void capture_after(std::uint64_t later) { frame_target_ = frame_ + later; }

    std::string_view name() const override { return name_; }
    /// The inner backend's device.
    device_info device() const override { return device_; }
    std::uint32_t frame_latency() const override { return inner_->frame_latency(); }
    backend* wrapped() override { return inner_.get(); }

#define PACE_CAPTURED_CALL(ret, fn, params, args, qual) ret fn params qual override;
    PACE_BACKEND_CALLS(PACE_CAPTURED_CALL)
    PACE_BACKEND_FRAME_CALLS(PACE_CAPTURED_CALL)
#undef PACE_CAPTURED_CALL

    /// Whether the frame has run, and what was taken.
    bool captured() const { return done_; }
    /// What was captured so far: the resources made and the latest frame's stream.
    const frame_capture& capture() const { return capture_; }

private:
    using key = std::tuple<int, std::uint32_t, std::uint32_t>;  ///< pool, index, generation
    void add(int pool, captured_handle h, resource_desc d);
    void remove(int pool, captured_handle h);
    /// The inner backend's destroy, then the record's.
    template <class H>
    status forget(int pool, H h);
    void apply_updates(const command_stream& s);
    void take_used();
    void take_mapped(const command_stream& s);
    void take_storage();
    status run(const command_stream& s, bool ends_frame);

    std::unique_ptr<backend> inner_;
    std::string name_;
    device_info device_;
    std::uint64_t frame_target_;
    std::uint64_t frame_ = 0;
    bool done_ = false;
    std::uint64_t next_order_ = 0;
    std::map<std::uint64_t, resource> live_;  ///< by creation order
    std::map<key, std::uint64_t> order_of_;
    std::map<key, std::span<std::byte>> mapped_;  ///< mapped buffers' memory, as map_buffer gave it
    std::map<key, float> scaled_;                 ///< render targets made with a scale
    frame_capture capture_;
};

}  // namespace pace::capture
