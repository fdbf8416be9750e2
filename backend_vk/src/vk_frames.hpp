// The Vulkan backend's frames in flight: each slot's command buffers (a primary, and the
// secondaries its recording workers use), fence, timestamp queries and staging; and the frame
// being recorded, carried from part to part (vk_execute.cpp records into them).
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "pace/device/backend.hpp"
#include "vk_pools.hpp"

namespace pace::vk {

inline constexpr std::uint32_t frames_in_flight = 3;
inline constexpr std::uint32_t max_timestamps = 128;

// Recording splits into ranges: the frame's primary command buffer holds the passes' begin and
// end; a pass's own commands go into a secondary of worker 0, and each draw range (begin_range)
// into a secondary from a worker's own pool, so up to max_recording_workers workers record a
// pass's ranges side by side.
inline constexpr std::uint32_t max_recording_workers = 8;

struct vk_worker {
    VkCommandPool pool = VK_NULL_HANDLE;
    std::vector<VkCommandBuffer> secondaries;  // reused frame after frame
    std::uint32_t used = 0;
};

struct vk_frame {
    VkCommandPool pool = VK_NULL_HANDLE;
    VkCommandBuffer cmd = VK_NULL_HANDLE;
    std::array<vk_worker, max_recording_workers> workers;
    VkFence fence = VK_NULL_HANDLE;
    bool submitted = false;
    VkQueryPool queries = VK_NULL_HANDLE;
    std::vector<std::pair<std::string, std::array<std::uint32_t, 2>>> timed;  // pass -> queries
    std::uint32_t queries_used = 0;
    vk_buffer staging;           // uploads recorded in this frame
    VkDeviceSize staging_used = 0;
    // Staging buffers outgrown while the frame was recorded: its copies still read them, so
    // they go when the frame's fence says the device is done with it.
    std::vector<vk_buffer> retired_staging;
};

struct vk_recorder;

struct vk_frames {
    std::array<vk_frame, frames_in_flight> slots;
    std::uint32_t slot = 0;   // the one being recorded: index % frames_in_flight
    std::uint64_t index = 0;  // frames begun
    std::vector<gpu_pass_time> latest_times;
    // The first Vulkan call of this frame that failed (vk_device::frame_check), from any recording
    // thread: the frame is not submitted and execute returns it.
    std::mutex failure_lock;
    std::optional<error> failure;
    std::array<VkSemaphore, frames_in_flight> acquired{};  // per frame: swapchain image ready

    // The frame being recorded, carried from part to part (execute_part) until execute submits it.
    struct frame_recording {
        bool open = false;
        bool presenting = false;
        std::uint32_t image = 0;  // the swapchain image, when presenting
        VkCommandBuffer primary = VK_NULL_HANDLE;
        VkCommandBuffer cmd = VK_NULL_HANDLE;  // the primary, or the open pass's own secondary
        VkDeviceSize pass_used = 0;            // bytes of this frame's pass-constants slot
        std::uint64_t errors_before = 0;
        bool in_pass = false;
        vk_image* target_color = nullptr;
        std::optional<std::uint32_t> pass_offset;
    } recording;
    struct recorder_deleter {
        void operator()(vk_recorder* r) const;  // where vk_recorder is complete
    };
    std::unique_ptr<vk_recorder, recorder_deleter> pass_recorder;  // the walker's recorder for the open pass
};

}  // namespace pace::vk
