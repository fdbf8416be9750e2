/// \file
/// A captured frame replayed on a backend: its resources made again in their order (each
/// captured handle mapped to the new one), its stream rewritten to the new handles, and run as
/// many times as asked. A handle the capture does not hold is mapped to one no backend gives
/// out, so the validating layer reports it instead of a wrong object being drawn.
#pragma once

#include <map>
#include <memory>
#include <tuple>
#include <vector>

#include "pace/device/backend.hpp"
#include "pace/capture/capture.hpp"

namespace pace::capture {

/// Recreates a captured frame's resources on any backend and executes its stream.
class replayer {
public:
    /// Makes every resource of `c` on `b` (which must outlive the replayer). Fails, destroying
    /// what it made, with the first resource the backend refuses, named.
    static result<std::unique_ptr<replayer>> create(backend& b, const frame_capture& c);
    ~replayer();
    replayer(const replayer&) = delete;
    replayer& operator=(const replayer&) = delete;

    /// Executes the frame once.
    status frame() { return backend_.execute(stream_); }
    /// The stream as this backend runs it (the capture's, with the new handles).
    const command_stream& stream() const { return stream_; }
    /// Resources made from the capture.
    std::size_t resources() const { return made_.size(); }

private:
    explicit replayer(backend& b) : backend_(b) {}
    status make(const resource& r);
    template <class H>
    H mapped(int pool, captured_handle h) const;
    void rewrite(const command_stream& from);

    backend& backend_;
    std::map<std::tuple<int, std::uint32_t, std::uint32_t>, std::pair<std::uint32_t, std::uint32_t>> map_;
    struct made { int pool; std::uint32_t index, generation; };
    std::vector<made> made_;  ///< in creation order; destroyed in reverse
    command_stream stream_;
};

}  // namespace pace::capture
