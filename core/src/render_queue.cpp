#include "pace/render_queue.hpp"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cstring>

#include "pace/parallel.hpp"
#include "pace/scene_database.hpp"
#include "pace/sort_key.hpp"

namespace pace {

void render_queue::begin(std::uint8_t pass, const camera& cam, std::uint8_t contexts) {
    pass_ = pass;
    contexts_ = contexts;
    camera_ = cam;
    frustum_ = cam.get_frustum();
    entries_.clear();
    infos_.clear();
    batches_.clear();
    lists_.clear();
    instances_ = 0;
    stats_ = {};
}

std::uint32_t render_queue::prepare(frame_context& ctx, const camera& cam, std::uint8_t contexts) {
    begin(ctx.pass_index, cam, contexts);
    for (std::uint32_t i = 0; i < ctx.lists.size(); ++i) insert_visible(*ctx.lists[i], i, ctx.prof);
    sort(ctx.prof, ctx.sort);
    return instance_count();
}

namespace {
// Transforms per culling chunk, and jobs per chunk when a list is scanned job by job. Fixed,
// not derived from the thread count, so chunk boundaries (and results) never vary.
constexpr std::size_t cull_chunk = 1 << 14;
}  // namespace

void render_queue::insert_visible(const submission_list& list, std::uint32_t list_index, profiler& prof) {
    if (lists_.size() <= list_index) lists_.resize(list_index + 1, nullptr);
    lists_[list_index] = &list;
    const std::size_t n = list.transform_count();
    const float* xs = list.sphere_x().data();
    const float* ys = list.sphere_y().data();
    const float* zs = list.sphere_z().data();
    const float* rs = list.sphere_r().data();
    const std::span<const render_job> jobs = list.jobs();
    const bool grouped = list.grouped();
    const std::size_t cull_chunks = (n + cull_chunk - 1) / cull_chunk;
    const std::size_t key_chunks = grouped ? cull_chunks : (jobs.size() + cull_chunk - 1) / cull_chunk;
    if (chunks_.size() < std::max(cull_chunks, key_chunks)) chunks_.resize(std::max(cull_chunks, key_chunks));
    {
        auto zone = prof.scoped(stage::cull);
        const std::array<plane, 6> p = frustum_.planes;
        parallel_for(std::size_t(0), cull_chunks, [&](std::size_t c) {
            std::vector<std::uint32_t>& out = chunks_[c].visible;
            out.clear();
            const std::size_t end = std::min(n, (c + 1) * cull_chunk);
            for (std::size_t i = c * cull_chunk; i < end; ++i) {
                // Six plane tests on structure-of-arrays spheres: a branch-free inner loop.
                bool inside = true;
                for (int k = 0; k < 6; ++k)
                    inside &= p[k].normal.x * xs[i] + p[k].normal.y * ys[i] + p[k].normal.z * zs[i] + p[k].d >= -rs[i];
                if (inside) out.push_back(static_cast<std::uint32_t>(i));
            }
        });
        for (std::size_t c = 0; c < cull_chunks; ++c)
            stats_.visible_transforms += static_cast<std::uint32_t>(chunks_[c].visible.size());
    }

    auto zone = prof.scoped(stage::key);
    const glm::vec3 eye = camera_.position();
    const float inv_far = 1.0f / camera_.far_plane();
    auto depth_of = [&](std::uint32_t t) {
        const glm::vec3 c{xs[t], ys[t], zs[t]};
        return sort_key::quantize_depth(glm::length(c - eye) * inv_far);
    };
    const std::uint8_t contexts = contexts_;
    auto push = [&](chunk& ch, std::uint32_t j, std::uint32_t depth24) {
        const render_job& job = jobs[j];
        if (!(job.contexts & contexts)) return;  // nothing to draw in this pass's contexts
        ch.entries.push_back({sort_key::encode(pass_, job.translucent, job.material_key, depth24),
                              static_cast<std::uint32_t>(ch.entries.size())});
        ch.infos.push_back({list_index, j, job.transform, job.material.index, job.mesh.index, job.submesh});
    };
    if (grouped) {
        const std::uint32_t* begin = list.job_begin().data();
        const std::uint32_t* count = list.job_count().data();
        parallel_for(std::size_t(0), key_chunks, [&](std::size_t c) {
            chunk& ch = chunks_[c];
            ch.entries.clear();
            ch.infos.clear();
            for (std::uint32_t t : ch.visible) {
                const std::uint32_t d = depth_of(t);
                for (std::uint32_t j = begin[t]; j < begin[t] + count[t]; ++j) push(ch, j, d);
            }
        });
    } else {
        visible_mask_.assign(n, 0);
        for (std::size_t c = 0; c < cull_chunks; ++c)
            for (std::uint32_t t : chunks_[c].visible) visible_mask_[t] = 1;
        parallel_for(std::size_t(0), key_chunks, [&](std::size_t c) {
            chunk& ch = chunks_[c];
            ch.entries.clear();
            ch.infos.clear();
            const std::size_t end = std::min(jobs.size(), (c + 1) * cull_chunk);
            for (std::size_t j = c * cull_chunk; j < end; ++j)
                if (visible_mask_[jobs[j].transform]) push(ch, std::uint32_t(j), depth_of(jobs[j].transform));
        });
    }
    // Join the buckets in chunk order: submission indices continue across chunks and lists.
    std::vector<std::size_t> base(key_chunks + 1, entries_.size());
    for (std::size_t c = 0; c < key_chunks; ++c) base[c + 1] = base[c] + chunks_[c].entries.size();
    entries_.resize(base[key_chunks]);
    infos_.resize(base[key_chunks]);
    parallel_for(std::size_t(0), key_chunks, [&](std::size_t c) {
        const chunk& ch = chunks_[c];
        for (std::size_t i = 0; i < ch.entries.size(); ++i) {
            const auto seq = static_cast<std::uint32_t>(base[c] + i);
            entries_[seq] = {ch.entries[i].key, seq};
            infos_[seq] = ch.infos[i];
        }
    });
    stats_.jobs = static_cast<std::uint32_t>(entries_.size());
}

void render_queue::sort(profiler& prof, sort_algorithm algorithm) {
    {
        auto zone = prof.scoped(stage::sort);
        auto less = [](const entry& a, const entry& b) { return a.key != b.key ? a.key < b.key : a.seq < b.seq; };
        switch (algorithm) {
            case sort_algorithm::std_sort: std::sort(entries_.begin(), entries_.end(), less); break;
            case sort_algorithm::tbb_sort: tbb::parallel_sort(entries_.begin(), entries_.end(), less); break;
            case sort_algorithm::radix:
                scratch_.resize(entries_.size());
                radix_sort(entries_, scratch_);
                break;
        }
    }
    auto zone = prof.scoped(stage::encode);
    build_batches();
}

std::vector<render_queue::job_ref> render_queue::sorted_jobs() const {
    std::vector<job_ref> out;
    out.reserve(entries_.size());
    for (const entry& e : entries_) out.push_back({infos_[e.seq].list, infos_[e.seq].job});
    return out;
}

void render_queue::build_batches() {
    batches_.clear();
    instances_ = 0;
    const auto n = static_cast<std::uint32_t>(entries_.size());
    sorted_.resize(n);
    parallel_for(std::size_t(0), (std::size_t(n) + cull_chunk - 1) / cull_chunk, [&](std::size_t c) {
        const std::uint32_t end = std::uint32_t(std::min<std::size_t>(n, (c + 1) * cull_chunk));
        for (std::uint32_t i = std::uint32_t(c * cull_chunk); i < end; ++i) sorted_[i] = infos_[entries_[i].seq];
    });

    // A batch is a run of jobs drawing the same submesh with the same material.
    for (std::uint32_t i = 0; i < n; ++i) {
        const job_info& j = sorted_[i];
        const bool same = i > 0 && j.material == sorted_[i - 1].material && j.mesh == sorted_[i - 1].mesh &&
                          j.submesh == sorted_[i - 1].submesh;
        if (same)
            batches_.back().end = i + 1;
        else
            batches_.push_back({i, i + 1, 0, false});
    }
    const batch* written = nullptr;  // the last batch that wrote its own range
    for (batch& b : batches_) {
        const std::uint32_t len = b.end - b.begin;
        bool same = written && written->end - written->begin == len;
        for (std::uint32_t k = 0; same && k < len; ++k) {
            const job_info& x = sorted_[written->begin + k];
            const job_info& y = sorted_[b.begin + k];
            same = x.list == y.list && x.transform == y.transform;
        }
        if (same) {
            b.instance = written->instance;
            b.reused = true;
        } else {
            b.instance = instances_;
            instances_ += len;
            written = &b;
        }
    }
    stats_.instances_written = instances_;
}

void render_queue::encode_instances(frame_context& ctx) {
    auto zone = ctx.prof.scoped(stage::encode);
    if (instances_ == 0) return;
    const auto allocation = ctx.stream.allocate_data(std::size_t(instances_) * instance_stride);
    const blob data = allocation.first;
    std::byte* const out = allocation.second;  // a plain name: clang 14 cannot capture structured bindings
    // Each batch that writes owns its range of the instance data: batches copy in parallel.
    parallel_for(std::size_t(0), batches_.size(), [&](std::size_t k) {
        const batch& b = batches_[k];
        if (b.reused) return;
        std::byte* dst = out + std::size_t(b.instance) * instance_stride;
        for (std::uint32_t i = b.begin; i < b.end; ++i, dst += instance_stride)
            std::memcpy(dst, &lists_[sorted_[i].list]->transforms()[sorted_[i].transform], instance_stride);
    });
    ctx.stream.update_buffer({.buffer = ctx.instance_buffer,
                              .offset = std::uint64_t(ctx.first_instance) * instance_stride,
                              .data = data});
}

void render_queue::encode_draws(frame_context& ctx) {
    if (batches_.empty()) return;
    const auto start = profiler::clock::now();
    double handing_over_ms = 0;  // in ctx.range_encoded: the renderer's, not the encoder's
    auto range_done = [&](std::size_t first, std::size_t last) {
        if (!ctx.range_encoded) return;
        std::uint32_t jobs = 0;
        for (std::size_t k = first; k < last; ++k) jobs += batches_[k].end - batches_[k].begin;
        handing_over_ms += ctx.range_encoded(jobs);
    };
    const std::size_t ranges = (batches_.size() + batches_per_range - 1) / batches_per_range;
    if (ranges == 1) {
        encode_range(ctx, 0, batches_.size(), ctx.stream, stats_);
        range_done(0, batches_.size());
        ctx.prof.record(stage::encode, start, profiler::clock::now(), handing_over_ms);
        return;
    }
    // Ranges are fixed by batch count, not thread count, so the stream is the same for any
    // number of threads. Each is encoded into its own stream, then appended in order.
    if (range_streams_.size() < ranges) range_streams_.resize(ranges);
    std::vector<queue_stats> range_stats(ranges);
    parallel_for(std::size_t(0), ranges, [&](std::size_t r) {
        command_stream& rs = range_streams_[r];
        rs.clear();
        const std::size_t first = r * batches_per_range, last = std::min(batches_.size(), first + batches_per_range);
        rs.begin_range({.index = std::uint32_t(r)});
        encode_range(ctx, first, last, rs, range_stats[r]);
    });
    for (std::size_t r = 0; r < ranges; ++r) {
        ctx.stream.append(range_streams_[r]);
        stats_.batches += range_stats[r].batches;
        stats_.binds_skipped += range_stats[r].binds_skipped;
        range_done(r * batches_per_range, std::min(batches_.size(), (r + 1) * batches_per_range));
    }
    ctx.prof.record(stage::encode, start, profiler::clock::now(), handing_over_ms);
}

void render_queue::encode_range(frame_context& ctx, std::size_t first, std::size_t last, command_stream& s,
                                queue_stats& st) const {
    // The encoder's view of bound state; a range starts with nothing bound.
    pipeline_handle pipeline;
    parameter_block_handle parameters;
    std::array<buffer_handle, vertex_format::max_streams> vbufs{};
    std::array<std::uint64_t, vertex_format::max_streams> voffs{};
    buffer_handle ibuf;
    std::uint64_t ioff = 0;
    s.bind_instances({.buffer = ctx.instance_buffer, .offset = 0});

    for (std::size_t k = first; k < last; ++k) {
        const batch& b = batches_[k];
        const job_info& first_job = sorted_[b.begin];
        const render_job& job = lists_[first_job.list]->jobs()[first_job.job];
        const mesh* m = ctx.scene.get(job.mesh);
        const material* mat = ctx.scene.get(job.material);
        if (!m || !mat || job.submesh >= m->submeshes.size()) {
            log(log_level::error, log_code::stale_handle, "render_queue: a job's mesh or material is gone; batch skipped");
            continue;
        }
        const submesh& sm = m->submeshes[job.submesh];
        for (const material_pass& mp : mat->passes) {
            if (!(material_context::bit(mp.context) & contexts_)) continue;
            if (mp.pipeline != pipeline) {
                s.bind_pipeline({.pipeline = mp.pipeline});
                pipeline = mp.pipeline;
            } else {
                ++st.binds_skipped;
            }
            const std::uint32_t streams = std::max<std::uint32_t>(m->format.stream_count(), 1);
            for (std::uint32_t v = 0; v < streams; ++v) {
                if (m->vertex_buffers[v] != vbufs[v] || m->vertex_offsets[v] != voffs[v]) {
                    s.bind_vertex_buffer({.stream = v, .buffer = m->vertex_buffers[v], .offset = m->vertex_offsets[v]});
                    vbufs[v] = m->vertex_buffers[v];
                    voffs[v] = m->vertex_offsets[v];
                } else {
                    ++st.binds_skipped;
                }
            }
            if (m->index_buffer != ibuf || m->index_offset != ioff) {
                s.bind_index_buffer({.buffer = m->index_buffer, .offset = m->index_offset,
                                     .format = static_cast<std::uint32_t>(m->index_type)});
                ibuf = m->index_buffer;
                ioff = m->index_offset;
            } else {
                ++st.binds_skipped;
            }
            if (mp.parameters != parameters) {
                s.bind_parameters({.parameters = mp.parameters});
                parameters = mp.parameters;
            } else {
                ++st.binds_skipped;
            }
            s.draw_indexed({.index_count = sm.index_count,
                            .first_index = sm.first_index,
                            .base_vertex = sm.base_vertex,
                            .instance_count = b.end - b.begin,
                            .first_instance = ctx.first_instance + b.instance});
            ++st.batches;
        }
    }
}

}  // namespace pace
