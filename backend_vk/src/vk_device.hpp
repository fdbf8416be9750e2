// The Vulkan 1.3 backend object. Split by concern: vk_instance.cpp (instance, validation,
// device choice), vk_device.cpp (creation, one-time submits, read-back, counters),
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
#include "vk_memory.hpp"
#include "vk_window.hpp"

namespace pace::vk {

inline constexpr std::uint32_t frames_in_flight = 3;
inline constexpr std::uint32_t instance_binding = PACE_INSTANCE_BINDING;  // instance_layout.h
inline constexpr std::uint32_t max_textures = std::uint32_t(parameter_block_desc::max_textures);
inline constexpr std::uint32_t max_timestamps = 128;

std::string result_name(VkResult r);

struct vk_buffer {
    std::string name;
    buffer_usage usage;
    VkDeviceSize size = 0;        // as asked; a ring holds frames_in_flight of these
    VkBuffer buffer = VK_NULL_HANDLE;
    vk_allocation memory;
    bool ring = false;            // dynamic_discardable: one region per frame in flight
};

struct vk_image {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    VkImageView depth_view = VK_NULL_HANDLE;  // depth and stencil: the depth aspect alone, for sampling
    vk_allocation memory;
    VkFormat format = VK_FORMAT_UNDEFINED;
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    std::uint32_t width = 0, height = 0, levels = 1;
    VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;  // as of the latest recorded command
    bool owned_by_target = false;
    VkImageView sampled_view() const { return depth_view ? depth_view : view; }
    // The layout it is drawn into as an attachment.
    VkImageLayout attachment_layout() const {
        return aspect == VK_IMAGE_ASPECT_COLOR_BIT                             ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL
               : aspect == (VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT) ? VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL
                                                                                     : VK_IMAGE_LAYOUT_DEPTH_ATTACHMENT_OPTIMAL;
    }
};

struct vk_target {
    render_target_desc desc;  // as created: a resize rebuilds a scaled target from it
    texture_handle color;  // absent in a depth-only target
    texture_handle depth;  // absent when the target has no depth
    std::uint32_t width = 0, height = 0;
    texture_format format = texture_format::rgba8;
    // Multisampled: what passes draw into; the colour resolves into `color` as each pass ends.
    vk_image ms_color, ms_depth;
};

// The attachment formats and sample count of a target: what a pipeline and a secondary command
// buffer drawing into it are made for (UNDEFINED colour or depth where it has none).
struct vk_attachments {
    VkFormat color = VK_FORMAT_UNDEFINED;
    VkFormat depth = VK_FORMAT_UNDEFINED;
    VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
    auto operator<=>(const vk_attachments&) const = default;
};

struct vk_parameters {
    VkBuffer ubo = VK_NULL_HANDLE;
    vk_allocation memory;
    VkDescriptorSet set = VK_NULL_HANDLE;
    std::vector<texture_binding> textures;
};

struct vk_pipeline_object {
    pipeline_desc desc;  // a compute pipeline's: its name and program only
    std::uint64_t key = 0;
    // Built on first use for each kind of target it draws into.
    std::map<vk_attachments, VkPipeline> variants;
    VkPipeline compute = VK_NULL_HANDLE;  // a compute pipeline, built at creation
};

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
    friend struct vk_executor;  // vk_execute.cpp: the frame's walker, one member per command
    vk_device(const backend_options& options, const application_vulkan& app) : options_(options), app_(app) {}
    status init();
    status create_device();  // chooses a physical device and makes a device on it
    status init_device();    // everything on the device, Pace's or the application's
    status create_instance();
    status choose_device();
    status create_layouts();
    void name_object(VkObjectType type, std::uint64_t handle, const std::string& name);

    // Records `record` into a one-time command buffer, submits it and waits.
    status submit_now(const std::function<void(VkCommandBuffer)>& record);
    result<vk_buffer> make_buffer(const std::string& name, VkDeviceSize size, VkBufferUsageFlags usage,
                                  VkMemoryPropertyFlags memory);
    void free_buffer(vk_buffer& b);
    // The host-visible buffer read-backs copy through, kept and grown to the largest asked: a
    // fresh one per read of a 3840x2160 frame is 33 MB of new pages to fault in.
    result<vk_buffer*> readback_buffer(VkDeviceSize bytes);
    vk_buffer readback_{};
    result<vk_image> make_image(const std::string& name, std::uint32_t w, std::uint32_t h, std::uint32_t levels,
                                VkFormat format, VkImageUsageFlags usage, VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);
    void free_target_images(vk_target& t);  // its multisample images (its textures are in the pool)
    void free_image(vk_image& img);
    VkSampler sampler_for(const sampler_desc& s);
    void transition(VkCommandBuffer cmd, vk_image& img, VkImageLayout to);
    vk_target* target_of(render_target_handle h);
    result<vk_target> make_target(const render_target_desc& d);
    // Makes `t` again at the size its description gives beside the default target, keeping its
    // textures' handles; the parameter blocks' descriptor sets are written again after.
    status rebuild_target(vk_target& t);
    // Writes a parameter block's sampler slots (its textures, the blank one in the rest).
    void write_textures(const vk_parameters& p);
    VkDeviceSize ring_base(const vk_buffer& b) const { return b.ring ? VkDeviceSize(frame_slot_) * b.size : 0; }

    result<VkShaderModule> module_for(const compiled_program& program, VkShaderStageFlagBits stage);
    result<VkPipeline> variant(vk_pipeline_object& p, const vk_attachments& a);

    void read_timers(vk_frame& f);
    void begin_frame();
    status run(const command_stream& stream);  // a frame's part, recorded into the open frame
    // The worker's next secondary, begun inside dynamic rendering with these attachment formats.
    VkCommandBuffer next_secondary(vk_worker& w, const vk_attachments& a);
    // Records the pass's draw ranges (byte spans of the stream) side by side and executes them
    // into the primary in order; returns each range's recorder for its counts and errors.
    std::vector<vk_recorder> record_ranges(const command_stream& stream, vk_frame& f,
                                           std::span<const std::pair<std::size_t, std::size_t>> spans,
                                           const vk_recorder& pass, std::optional<std::uint32_t> pass_offset,
                                           VkCommandBuffer primary);
    friend struct vk_recorder;

    backend_options options_;
    application_vulkan app_;  // what the application lent: Pace destroys none of it
    device_info device_;
    VkInstance instance_ = VK_NULL_HANDLE;
    VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
    PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
    PFN_vkCmdBeginDebugUtilsLabelEXT begin_label_ = nullptr;
    PFN_vkCmdEndDebugUtilsLabelEXT end_label_ = nullptr;
    VkPhysicalDevice gpu_ = VK_NULL_HANDLE;
    VkPhysicalDeviceProperties gpu_props_{};
    VkDevice device_handle_ = VK_NULL_HANDLE;
    std::uint32_t queue_family_ = 0;
    VkQueue queue_ = VK_NULL_HANDLE;
    std::unique_ptr<vk_memory> memory_;
    VkCommandPool upload_pool_ = VK_NULL_HANDLE;

    VkDescriptorSetLayout pass_layout_ = VK_NULL_HANDLE;      // set 0: pass constants (dynamic offset)
    VkDescriptorSetLayout material_layout_ = VK_NULL_HANDLE;  // set 1: constants + textures
    VkDescriptorSetLayout storage_layout_ = VK_NULL_HANDLE;   // set 2: storage buffers, pushed
    PFN_vkCmdPushDescriptorSetKHR push_descriptors_ = nullptr;
    bool gpu_work_ = false;  // push descriptors, multi-draw indirect and indirect counts enabled
    VkPipelineLayout pipeline_layout_ = VK_NULL_HANDLE;
    VkDescriptorPool descriptor_pool_ = VK_NULL_HANDLE;
    VkPipelineCache pipeline_cache_ = VK_NULL_HANDLE;
    VkDescriptorSet pass_set_ = VK_NULL_HANDLE;
    vk_buffer pass_ring_;                                      // frames_in_flight x pass_slot_size
    static constexpr VkDeviceSize pass_slot_size = 64u << 10;

    handle_pool<vk_buffer, buffer_tag> buffers_;
    handle_pool<vk_image, texture_tag> textures_;
    handle_pool<vk_target, render_target_tag> targets_;
    handle_pool<vk_parameters, parameter_block_tag> parameters_;
    handle_pool<std::size_t, pipeline_tag> pipelines_;
    std::vector<vk_pipeline_object> pipeline_objects_;
    std::map<std::uint64_t, std::size_t> pipeline_index_;
    program_set programs_;  // built in and the application's (program_compiler.hpp)
    std::map<std::string, VkShaderModule> modules_;  // by "program.vert" / "program.frag"
    std::map<std::pair<int, bool>, VkSampler> samplers_;
    std::mutex variants_mutex_;  // range workers may build a pipeline variant at once
    vk_target default_target_;
    texture_handle blank_texture_;  // 1x1 white: fills sampler slots a parameter block leaves empty

    std::array<vk_frame, frames_in_flight> frames_;
    std::uint32_t frame_slot_ = 0;
    std::uint64_t frame_index_ = 0;
    std::vector<gpu_pass_time> latest_times_;
    bool timestamps_ = false;

    std::unique_ptr<vk_window> window_;                    // --context glfw
    std::array<VkSemaphore, frames_in_flight> acquired_{};  // per frame: swapchain image ready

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
    } frame_;
    struct recorder_deleter {
        void operator()(vk_recorder* r) const;  // where vk_recorder is complete
    };
    std::unique_ptr<vk_recorder, recorder_deleter> pass_recorder_;  // the walker's recorder for the open pass

    backend_counters counters_;
    struct vk_counts {
        std::uint64_t command_buffers = 0;  // primary and secondary command buffers recorded
        std::uint64_t submissions = 0;      // vkQueueSubmit2 calls
        std::uint64_t pipeline_binds = 0;
        std::uint64_t descriptor_binds = 0;  // vkCmdBindDescriptorSets calls
        std::uint64_t descriptor_writes = 0; // VkWriteDescriptorSet entries written
        std::uint64_t dispatches = 0;        // vkCmdDispatch and vkCmdDispatchIndirect
        std::uint64_t indirect_draws = 0;    // vkCmdDrawIndexedIndirect(Count) commands
    } vk_counts_;
    std::uint64_t warnings_ = 0;
};

}  // namespace pace::vk
