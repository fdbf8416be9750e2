#include "report.hpp"

#include <algorithm>
#include <cstdio>

namespace pace::pacemark {

std::string hex64(std::uint64_t v) {
    char buf[19];
    std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(v));
    return buf;
}

namespace {

double per_second(double count, double ms) { return ms > 0 ? count * 1000.0 / ms : 0.0; }

std::string si(double v) {
    char buf[32];
    if (v >= 1e9) std::snprintf(buf, sizeof buf, "%.2f G", v / 1e9);
    else if (v >= 1e6) std::snprintf(buf, sizeof buf, "%.2f M", v / 1e6);
    else if (v >= 1e3) std::snprintf(buf, sizeof buf, "%.2f k", v / 1e3);
    else std::snprintf(buf, sizeof buf, "%.0f ", v);
    return buf;
}

}  // namespace

std::vector<std::pair<std::string, double>> details_per_frame(const run_result& r) {
    std::vector<std::pair<std::string, double>> out;
    for (const named_count& after : r.details_after) {
        if (after.name.rfind("objects.", 0) == 0) continue;  // live objects (the validating layer's): a level, not a rate
        std::uint64_t before = 0;
        for (const named_count& b : r.details_before)
            if (b.name == after.name) before = b.value;
        out.emplace_back(after.name, double(after.value - before) / double(std::max(1u, r.opts.frames)));
    }
    return out;
}

// The stages timed on the calling thread, which add up to the frame: the scene's update (the
// crowd scene's agents) and resubmit (with --resubmit), the renderer's cull, key, sort and encode; the backend's execute (turning the stream into API calls or command
// buffers), submit (vkQueueSubmit2, glFlush) and present (waiting for a free frame slot, and
// presenting to a window).
static constexpr stage cpu_stages[] = {stage::update, stage::resubmit, stage::cull,   stage::key,    stage::sort,
                                       stage::encode, stage::execute,  stage::submit, stage::present};

std::string bottleneck(const run_result& r) {
    const double frame = r.stage_median_ms[std::size_t(stage::frame)];
    if (frame <= 0) return "unknown (no frames)";
    auto ms = [&](stage s) { return r.stage_median_ms[std::size_t(s)]; };
    stage worst = stage::cull;
    for (stage s : {stage::update, stage::resubmit, stage::cull, stage::key, stage::sort, stage::encode})
        if (ms(s) > ms(worst)) worst = s;
    const double backend_ms = ms(stage::execute) + ms(stage::submit) + ms(stage::present);
    char buf[200];
    if (backend_ms > ms(worst)) {
        if (ms(stage::present) > ms(stage::execute) + ms(stage::submit))
            std::snprintf(buf, sizeof buf, "GPU-bound: %s waits %.0f%% of the frame for the device to finish earlier frames",
                          r.backend.c_str(), 100.0 * ms(stage::present) / frame);
        else
            std::snprintf(buf, sizeof buf,
                          "backend-bound: %s spends %.0f%% of the frame executing the stream (execute %.0f%%, submit %.0f%%, "
                          "present/wait %.0f%%)",
                          r.backend.c_str(), 100.0 * backend_ms / frame, 100.0 * ms(stage::execute) / frame,
                          100.0 * ms(stage::submit) / frame, 100.0 * ms(stage::present) / frame);
    } else {
        std::snprintf(buf, sizeof buf, "CPU-bound in %s (%.0f%% of the frame)", std::string(to_string(worst)).c_str(),
                      100.0 * ms(worst) / frame);
    }
    return buf;
}

std::string profile_text(const run_result& r) {
    const double frame = r.stage_median_ms[std::size_t(stage::frame)];
    std::string out = "  profile      ";
    char buf[96];
    double sum = 0;
    for (stage s : cpu_stages) {
        const double ms = r.stage_median_ms[std::size_t(s)];
        sum += ms;
        std::snprintf(buf, sizeof buf, "%s %.0f%%  ", s == stage::present ? "present/wait" : std::string(to_string(s)).c_str(),
                      frame > 0 ? 100.0 * ms / frame : 0.0);
        out += buf;
    }
    std::snprintf(buf, sizeof buf, "other %.0f%%  (shares of the median frame, %.3f ms)\n",
                  frame > 0 ? std::max(0.0, 100.0 * (frame - sum) / frame) : 0.0, frame);
    out += buf;
    out += "  bottleneck   " + bottleneck(r) + "\n";
    return out;
}

nlohmann::json to_json(const run_result& r) {
    using nlohmann::json;
    json state = json::object();
    const command_type kinds[] = {command_type::bind_pipeline, command_type::bind_vertex_buffer,
                                  command_type::bind_index_buffer, command_type::bind_parameters,
                                  command_type::bind_instances};
    for (command_type k : kinds) state[std::string(to_string(k))] = r.counts.of(k);
    state["total"] = r.counts.state_changes();

    json stages = json::object();
    for (std::size_t s = 0; s < stage_count; ++s)
        if (static_cast<stage>(s) != stage::frame) stages[std::string(to_string(static_cast<stage>(s)))] = r.stage_median_ms[s];

    json details = json::object();
    for (const auto& [name, per_frame] : details_per_frame(r)) details[name] = per_frame;
    const double median = r.frame_ms.median;
    return json{
        {"schema", "pace.pacemark/1"},
        {"backend", r.backend},
        {"device", r.device.name + " (" + r.device.version + ")"},
        {"size", {{"width", r.opts.width}, {"height", r.opts.height}}},
        {"scene", r.opts.scene},
        {"mesh", r.opts.mesh.empty() ? (r.opts.scene == "crowd" ? "figure" : "box") : r.opts.mesh},
        {"instances", r.opts.instances},
        {"visible_instances", r.visible_instances},
        {"culled_instances", r.culled_instances},
        {"occluded_instances", r.occluded_instances},
        {"culling", {{"mode", r.opts.culling},
                     {"occlusion", r.opts.occlusion},
                     {"gpu_sets", r.gpu_sets},
                     {"gpu_counts_frame", r.gpu_sets ? json(r.gpu_counts_frame) : json(nullptr)}}},
        {"jobs", r.jobs},
        {"frames", r.opts.frames},
        {"warmup", r.opts.warmup},
        {"frame_ms", {{"median", median}, {"p95", r.frame_ms.p95}, {"min", r.frame_ms.min}, {"max", r.frame_ms.max}}},
        {"instances_per_s", per_second(r.visible_instances, median)},
        {"triangles_per_s", per_second(double(r.counts.triangles), median)},
        {"draw_calls", r.counts.draws},
        {"triangles", r.counts.triangles},
        {"lod_instances", r.lod_instances},
        {"state_changes", state},
        {"stages_ms", stages},
        {"threads", r.threads},
        {"pipeline", r.opts.pipeline},
        {"intermediary_submission", {{"jobs", r.opts.intermediary}, {"parts", r.parts}}},
        {"sort", r.opts.sort},
        {"command_stream_hash", hex64(r.stream_hash)},
        {"frame_hash", hex64(r.frame_hash)},
        {"resident_mib", {{"before_first_frame", double(r.resident_before_kib) / 1024.0},
                          {"peak_while_rendering", double(r.resident_peak_kib) / 1024.0}}},
        {"backend_counters_per_frame", details},
        {"bottleneck", bottleneck(r)},
    };
}

std::string summary(const run_result& r) {
    const double median = r.frame_ms.median;
    char buf[1024];
    std::string out;
    std::snprintf(buf, sizeof buf, "pacemark: %s on %s (%s), %ux%u, %u instances of %s, %u frames (+%u warm-up)\n",
                  r.backend.c_str(), r.device.name.c_str(), r.device.version.c_str(), r.opts.width, r.opts.height,
                  r.opts.instances,
                  r.opts.mesh.empty() ? (r.opts.scene == "crowd" ? "the walking figure" : "box") : r.opts.mesh.c_str(),
                  r.opts.frames, r.opts.warmup);
    out += buf;
    std::snprintf(buf, sizeof buf, "  last frame   %u visible instances, %llu draws, %u state changes, %llu triangles\n",
                  r.visible_instances, static_cast<unsigned long long>(r.counts.draws), r.counts.state_changes(),
                  static_cast<unsigned long long>(r.counts.triangles));
    out += buf;
    if (r.lod_instances.size() > 1) {
        out += "  LOD levels   ";
        for (std::size_t l = 0; l < r.lod_instances.size(); ++l) {
            std::snprintf(buf, sizeof buf, "%s%zu: %u", l ? ", " : "", l, r.lod_instances[l]);
            out += buf;
        }
        out += " instances (" + std::string(r.opts.lod ? "LOD on" : "--lod off") + ", the last level is the impostor)\n";
    }
    std::snprintf(buf, sizeof buf, "  frame        median %.3f ms, p95 %.3f ms, min %.3f ms, max %.3f ms\n", median,
                  r.frame_ms.p95, r.frame_ms.min, r.frame_ms.max);
    out += buf;
    std::snprintf(buf, sizeof buf, "  throughput   %sinstances/s, %striangles/s\n",
                  si(per_second(r.visible_instances, median)).c_str(),
                  si(per_second(double(r.counts.triangles), median)).c_str());
    out += buf;
    out += "  stages (ms)  ";
    for (std::size_t s = 0; s < stage_count; ++s) {
        if (static_cast<stage>(s) == stage::frame) continue;
        std::snprintf(buf, sizeof buf, "%s %.3f  ", std::string(to_string(static_cast<stage>(s))).c_str(),
                      r.stage_median_ms[s]);
        out += buf;
    }
    out += "(medians)\n";
    out += profile_text(r);
    std::string objects;
    for (const named_count& d : r.details_after)
        if (d.name.rfind("objects.", 0) == 0) objects += d.name.substr(8) + " " + std::to_string(d.value) + "  ";
    if (!objects.empty()) out += "  live objects " + objects + "\n";
    if (!details_per_frame(r).empty()) {
        out += "  per frame    ";
        for (const auto& [name, per_frame] : details_per_frame(r)) {
            std::snprintf(buf, sizeof buf, "%s %.1f  ", name.c_str(), per_frame);
            out += buf;
        }
        out += "\n";
    }
    if (r.resident_peak_kib > 0) {
        const double before = double(r.resident_before_kib) / 1024.0, peak = double(r.resident_peak_kib) / 1024.0;
        std::snprintf(buf, sizeof buf, "  memory       resident %.1f MiB before the first frame, peak %.1f MiB while rendering (%+.1f)\n",
                      before, peak, peak - before);
        out += buf;
    }
    std::snprintf(buf, sizeof buf, "  frame hash   %s (stream and instance data; %u threads, %s sort, %s pipeline)\n", hex64(r.frame_hash).c_str(),
                  r.threads, r.opts.sort.c_str(), r.opts.pipeline.c_str());
    out += buf;
    return out;
}

}  // namespace pace::pacemark
