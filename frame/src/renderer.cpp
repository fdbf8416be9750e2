#include "pace/frame/renderer.hpp"

#include <algorithm>
#include <chrono>

#include "pace/base/hash.hpp"
#include "pace/base/parallel.hpp"
#include "pace/frame/render_queue.hpp"
#include "device_instance_memory.hpp"
#include "gpu_culling.hpp"

namespace pace {

renderer::renderer(backend& b, scene_database& scene) : renderer(b, scene, 0, 0) {}

renderer::renderer(backend& b, scene_database& scene, std::uint32_t width, std::uint32_t height)
    : backend_(b), scene_(scene), width_(width), height_(height) {
    lists_.push_back(&own_list_);
    const extent2d target = backend_.default_target_size();
    if (width == 0 && height == 0) {
        width_ = target.width, height_ = target.height;
    } else if (target != extent2d{width, height}) {
        // Culling, LOD and every pass's viewport would use the wrong size: refuse to draw.
        size_error_ = make_error(log_code::invalid_argument,
                                 "renderer: made for " + std::to_string(width) + "x" + std::to_string(height) + " but the " +
                                     std::string(backend_.name()) + " backend's default target is " +
                                     std::to_string(target.width) + "x" + std::to_string(target.height) +
                                     "; make both the same size (or leave the renderer's size out)");
    }
}

status renderer::resize(std::uint32_t width, std::uint32_t height) {
    if (status s = backend_.resize(width, height); !s) return s;
    width_ = width, height_ = height;
    size_error_ = {};
    return {};
}

renderer::~renderer() {
    gpu_.reset();
    device_memory_.reset();  // the placed sets back in their own memory
    if (instances_.buffer.valid()) (void)backend_.destroy(instances_.buffer);
}

result<gpu_cull_counts> renderer::latest_gpu_counts() {
    gpu_cull_counts sum;
    if (!gpu_) return sum;
    if (status s = backend_.finish(); !s) return s.err();
    std::vector<cull_source> sources(lists_.begin(), lists_.end());
    sources.insert(sources.end(), sets_.begin(), sets_.end());
    for (std::size_t p = 0; p < passes_.size(); ++p)
        for (const cull_source& source : sources) {
            const gpu_cull_counts c = gpu_->counts(static_cast<std::uint8_t>(p), source, true);
            if (!c.valid) continue;
            sum.valid = true;
            sum.frame = c.frame;
            sum.culled += c.culled;
            sum.occluded += c.occluded;
            for (std::uint32_t l = 0; l < max_lod_levels; ++l) sum.lod_instances[l] += c.lod_instances[l];
        }
    return sum;
}

bool renderer::submit(const renderable& r) { return own_list_.submit(scene_, r); }

void renderer::submit(const submission_list& list) { lists_.push_back(&list); }

void renderer::submit(const instance_set& set) { sets_.push_back(&set); }

status renderer::place_on_device(instance_set& set) {
    if (!device_memory_)
        device_memory_ = std::make_unique<device_instance_memory>(backend_, std::max(backend_.frame_latency() + 1, min_instance_regions));
    return device_memory_->place(set, frame_index_);
}

void renderer::clear_submission_list() {
    own_list_.clear();
    lists_.resize(1);
    sets_.clear();
}

render_pass& renderer::add_pass(std::unique_ptr<render_pass> pass) {
    passes_.push_back(std::move(pass));
    return *passes_.back();
}

status renderer::replace_pass(std::size_t index, std::unique_ptr<render_pass> pass) {
    if (index >= passes_.size())
        return make_error(log_code::out_of_range, "replace_pass: no pass " + std::to_string(index) + " (have " +
                                                      std::to_string(passes_.size()) + ")");
    if (!pass) return make_error(log_code::invalid_argument, "replace_pass: null pass");
    passes_[index] = std::move(pass);
    return {};
}

void renderer::set_threads(std::uint32_t threads) {
    arena_ = std::make_unique<tbb::task_arena>(threads == 0 ? tbb::task_arena::automatic : int(threads));
}

status renderer::ensure_instance_capacity(std::uint32_t instances) {
    if (instances <= instances_.capacity && instances_.buffer.valid()) return {};
    // A quarter of headroom, so a crowd that comes a little more into view does not regrow it.
    const std::uint32_t capacity = std::max({instances + instances / 4, instances_.capacity * 2, 1024u});
    if (instances_.buffer.valid()) (void)backend_.destroy(instances_.buffer);
    instances_.buffer = {};
    instances_.memory = {};
    instances_.capacity = 0;
    instances_.regions = std::max(backend_.frame_latency() + 1, min_instance_regions);
    auto b = backend_.create_buffer({.name = "pace.instances",
                                     .kind = buffer_kind::instance,
                                     .usage = buffer_usage::mapped,
                                     .size = std::size_t(instances_.regions) * capacity * instance_stride});
    if (!b) return b.err();
    auto memory = backend_.map_buffer(*b);
    if (!memory) {
        (void)backend_.destroy(*b);
        return memory.err();
    }
    instances_.buffer = *b;
    instances_.memory = *memory;
    instances_.capacity = capacity;
    return {};
}

std::uint64_t renderer::frame_hash() const { return fnv1a(instances_.last, stream_.hash()); }

status renderer::hand_over(bool last) {
    const command_stream* piece = &stream_;
    if (hand_off_.handed > 0 || !last) {
        hand_off_.part.clear();
        hand_off_.part.append(stream_, hand_off_.handed, stream_.command_bytes());
        hand_off_.handed = stream_.command_bytes();
        hand_off_.jobs_since = 0;
        piece = &hand_off_.part;
    }
    ++stats_.parts;
    // execute's sum leaves out the submit and present/wait spans the backend records inside it.
    const double nested_before = profiler_.current(stage::submit) + profiler_.current(stage::present);
    const auto execute_start = pace::profiler::clock::now();
    backend_.set_profiler(&profiler_);
    status result = last ? backend_.execute(*piece) : backend_.execute_part(*piece);
    backend_.set_profiler(nullptr);
    profiler_.record(stage::execute, execute_start, pace::profiler::clock::now(),
                     profiler_.current(stage::submit) + profiler_.current(stage::present) - nested_before);
    return result;
}

status renderer::render() {
    if (!size_error_.ok()) return size_error_;
    const auto frame_start = pace::profiler::clock::now();
    stream_.clear();
    stats_ = {};
    auto context = [&](pace::profiler& prof) {
        frame_context c{scene_, lists_, sets_, stream_, prof};
        c.target_width = width_;
        c.target_height = height_;
        c.frame_index = frame_index_;
        c.time = float(time_);
        c.sort = sort_;
        c.gpu = gpu_.get();
        c.occlusion = occlusion_ && gpu_;
        return c;
    };
    if (culling_ == culling_mode::gpu && !gpu_) gpu_ = std::make_unique<gpu_culling>(backend_);
    if (culling_ == culling_mode::cpu) gpu_.reset();
    if (gpu_) gpu_->use_placed(device_memory_.get());
    frame_context ctx = context(profiler_);
    hand_off_.handed = 0;
    hand_off_.jobs_since = 0;
    hand_off_.error = {};
    if (hand_off_.jobs > 0)
        ctx.range_encoded = [this](std::uint32_t jobs) {
            hand_off_.jobs_since += jobs;
            if (hand_off_.jobs_since < hand_off_.jobs) return 0.0;
            const auto start = pace::profiler::clock::now();
            if (status s = hand_over(false); !s && hand_off_.error.ok()) hand_off_.error = s;
            return std::chrono::duration<double, std::milli>(pace::profiler::clock::now() - start).count();
        };

    if (passes_.size() > 256) return make_error(log_code::out_of_range, "render: more than 256 passes");
    // The passes prepare side by side, each timed by its own profiler; the stream is encoded
    // after, pass by pass, in order, so it is the same as if they had prepared one by one.
    std::vector<std::uint32_t> counts(passes_.size(), 0);
    if (pass_profilers_.size() < passes_.size()) pass_profilers_.resize(passes_.size());
    for (std::size_t i = 0; i < passes_.size(); ++i) pass_profilers_[i].set_tracing(profiler_.tracing());
    arena_->execute([&] {
        parallel_for(std::size_t(0), passes_.size(), [&](std::size_t i) {
            frame_context pass_ctx = context(pass_profilers_[i]);
            pass_ctx.pass_index = static_cast<std::uint8_t>(i);
            counts[i] = passes_[i]->enabled ? passes_[i]->prepare(pass_ctx) : passes_[i]->instances_when_disabled();
        });
    });
    std::vector<std::uint32_t> first(passes_.size(), 0);
    std::uint32_t total = 0;
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        profiler_.absorb(pass_profilers_[i]);
        first[i] = total;
        total += counts[i];
    }
    if (status s = ensure_instance_capacity(total); !s) return s;
    ctx.instance_buffer = instances_.buffer;
    const std::size_t region_bytes = std::size_t(instances_.capacity) * instance_stride;
    ctx.instance_base = std::uint64_t(frame_index_ % instances_.regions) * region_bytes;
    ctx.instance_memory = instances_.memory.subspan(std::size_t(ctx.instance_base), region_bytes);
    instances_.last = ctx.instance_memory.first(std::size_t(total) * instance_stride);
    arena_->execute([&] {
        for (std::size_t i = 0; i < passes_.size(); ++i) {
            ctx.pass_index = static_cast<std::uint8_t>(i);
            ctx.first_instance = first[i];
            if (!passes_[i]->enabled) {
                passes_[i]->encode_disabled(ctx);
                continue;
            }
            passes_[i]->encode(ctx);
            const queue_stats q = passes_[i]->stats();
            stats_.visible_instances += q.visible_transforms;
            stats_.culled_instances += q.culled_instances;
            stats_.occluded_instances += q.occluded_instances;
            stats_.gpu_sets += q.gpu_sets;
            stats_.gpu_visible_instances += q.gpu_visible;
            stats_.gpu_counts_frame = std::max(stats_.gpu_counts_frame, q.gpu_counts_frame);
            stats_.jobs += q.jobs;
            stats_.binds_skipped += q.binds_skipped;
            stats_.triangles += q.triangles;
            for (std::uint32_t l = 0; l < max_lod_levels; ++l) stats_.lod_instances[l] += q.lod_instances[l];
        }
    });
    stats_.draws = static_cast<std::uint32_t>(stream_.counts().draws);
    stats_.state_changes = stream_.counts().state_changes();

    status result = hand_over(true);
    if (result.ok() && !hand_off_.error.ok()) result = hand_off_.error;
    profiler_.record(stage::frame, frame_start, pace::profiler::clock::now());
    profiler_.end_frame();
    ++frame_index_;
    if (device_memory_) device_memory_->next_frame(frame_index_);
    return result;
}

}  // namespace pace
