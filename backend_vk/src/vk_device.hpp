// The Vulkan 1.3 backend object: the backend API over parts with one job each, held by value
// and handed by reference to the frame's walker and recorders (vk_execute.cpp, vk_recorder.hpp):
// the context (vk_context.hpp: instance, device, queue, memory), the layouts (vk_layouts.hpp),
// the resource pools (vk_pools.hpp), the pipeline cache (vk_pipeline_cache.hpp) and the frames
// in flight (vk_frames.hpp). Its code is split by concern: vk_instance.cpp (instance,
// validation, device choice), vk_device.cpp (creation, one-time submits, read-back, counters),
// vk_resources.cpp (buffers, images, samplers, targets, parameter blocks), vk_pipelines.cpp
// (shader modules, layouts, pipelines), vk_execute.cpp (recording a command stream, timers).
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include "pace/device/backend.hpp"
#include "pace/base/handle.hpp"
#include "pace/shaders/program_compiler.hpp"
#include "pace/vk/vk_backend.hpp"
#include "vk_context.hpp"
#include "vk_frames.hpp"
#include "vk_layouts.hpp"
#include "vk_check.hpp"
#include "vk_memory.hpp"
#include "vk_pipeline_cache.hpp"
#include "vk_pools.hpp"
#include "vk_window.hpp"

namespace pace::vk {

inline constexpr std::uint32_t instance_binding = PACE_INSTANCE_BINDING;  // instance_layout.h
inline constexpr std::uint32_t max_textures = std::uint32_t(parameter_block_desc::max_textures);


// What the device counted: the backend's counters, Vulkan's own figures for the report, and the
// validation warnings met.
struct vk_stats {
    backend_counters backend;
    struct {
        std::uint64_t command_buffers = 0;   // primary and secondary command buffers recorded
        std::uint64_t submissions = 0;       // vkQueueSubmit2 calls
        std::uint64_t pipeline_binds = 0;
        std::uint64_t descriptor_binds = 0;  // vkCmdBindDescriptorSets calls
        std::uint64_t descriptor_writes = 0; // VkWriteDescriptorSet entries written
        std::uint64_t dispatches = 0;        // vkCmdDispatch and vkCmdDispatchIndirect
        std::uint64_t indirect_draws = 0;    // vkCmdDrawIndexedIndirect(Count) commands
    } vk;
    std::uint64_t warnings = 0;
};

class vk_device final : public backend {
public:
    static result<std::unique_ptr<backend>> create(const backend_options& options, const application_vulkan& app);
    ~vk_device() override;

    std::string_view name() const override { return "vk"; }
    device_info device() const override { return device_; }
    // Frame F + frames_in_flight waits for frame F's fence before it starts.
    std::uint32_t frame_latency() const override { return frames_in_flight; }
    // Every call of the backend API (backend_api.inc), declared from the list.
    PACE_BACKEND_OVERRIDES

    void on_validation_message(bool is_error, const char* prefix, const char* message);
    static VkFormat color_format(texture_format f);
    // The attachment formats a pipeline or secondary drawing into `t` is built for: UNDEFINED
    // colour for a depth-only target.
    static VkFormat color_format(const vk_target& t) { return t.color.valid() ? color_format(t.format) : VK_FORMAT_UNDEFINED; }
    vk_attachments attachments_of(const vk_target& t);
    vk_window* window() { return window_.get(); }

private:
    vk_device(const backend_options& options, const application_vulkan& app) : options_(options), ledger_("vk", options), app_(app) {}
    status init();
    status create_device();  // chooses a physical device and makes a device on it
    status init_device();    // everything on the device, Pace's or the application's
    status create_instance();
    status choose_device();
    status create_layouts();

public:  // what the walker and the recorders use

    // Records `record` into a one-time command buffer, submits it and waits.
    status submit_now(const std::function<void(VkCommandBuffer)>& record);
    result<vk_buffer> make_buffer(const std::string& name, VkDeviceSize size, VkBufferUsageFlags usage,
                                  VkMemoryPropertyFlags memory);
    void free_buffer(vk_buffer& b);
    // pools.readback, grown to `bytes` when smaller.
    result<vk_buffer*> readback_buffer(VkDeviceSize bytes);
    result<vk_image> make_image(const std::string& name, std::uint32_t w, std::uint32_t h, std::uint32_t levels,
                                VkFormat format, VkImageUsageFlags usage, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);
    void free_target_images(vk_target& t);  // its multisample images (its textures are in the pool)
    void free_image(vk_image& img);
    status create_samplers();
    VkSampler sampler_for(const sampler_desc& s);
    void transition(VkCommandBuffer cmd, vk_image& img, VkImageLayout to);
    vk_target* target_of(render_target_handle h);
    result<vk_target> make_target(const render_target_desc& d);
    // Makes `t` again at the size its description gives beside the default target, keeping its
    // textures' handles; the parameter blocks' descriptor sets are written again after.
    status rebuild_target(vk_target& t);
    // Writes a parameter block's sampler slots (its textures, the blank one in the rest).
    void write_textures(const vk_parameters& p);
    VkDeviceSize ring_base(const vk_buffer& b) const { return b.ring ? VkDeviceSize(frames.slot) * b.size : 0; }

    result<VkShaderModule> module_for(const compiled_program& program, VkShaderStageFlagBits stage);
    result<VkPipeline> variant(vk_pipeline_object& p, const vk_attachments& a);

    void read_timers(vk_frame& f);
    void begin_frame();
    // A frame's Vulkan call: its failure is kept (the first of the frame) for execute to return.
    void frame_check(VkResult r, const char* call);
    status run(const command_stream& stream);  // a frame's part, recorded into the open frame
    // The worker's next secondary, begun inside dynamic rendering with these attachment formats.
    VkCommandBuffer next_secondary(vk_worker& w, const vk_attachments& a);
    // Records the pass's draw ranges (byte spans of the stream) side by side and executes them
    // into the primary in order; returns each range's recorder for its counts and errors.
    std::vector<vk_recorder> record_ranges(const command_stream& stream, vk_frame& f,
                                           std::span<const std::pair<std::size_t, std::size_t>> spans,
                                           const vk_recorder& pass, std::optional<std::uint32_t> pass_offset,
                                           VkCommandBuffer primary);

    // The parts, each with one job; the walker and the recorders work on them by reference.
    vk_context ctx;
    vk_layouts layouts;
    vk_pools pools;
    vk_pipeline_cache pipes;
    vk_frames frames;
    vk_stats stats;

private:
    backend_options options_;
    memory_ledger ledger_;  // what device memory holds, against the budget (vk_memory charges it)
    application_vulkan app_;  // what the application lent: Pace destroys none of it
    device_info device_;
    std::unique_ptr<vk_window> window_;  // --context glfw
};

}  // namespace pace::vk
