#include "options.hpp"

#include "pace/base/budget.hpp"

#include <algorithm>
#include <charconv>
#include <cstdlib>
#include <functional>
#include <map>

namespace pace::pacemark {

namespace {

// Limits a run on a small machine can meet: past them a run would take minutes or exhaust memory
// before it said a word. 8192x8192 is 256 MiB a colour target.
constexpr std::uint32_t max_instances = 1u << 24;
constexpr std::uint32_t max_side = 8192;
constexpr std::uint32_t max_threads = 1024;
constexpr long max_backends = 16;  // a list of backends runs each, interleaved: more is no comparison
constexpr std::size_t max_sweep_points = 256;  // each point is a whole run
const std::string instances_expected = "a whole number of instances from 1 to " + std::to_string(max_instances);
const std::string size_expected = "WxH, e.g. 1280x720, each side from 1 to " + std::to_string(max_side);
const std::string sweep_expected = "instances=N,N,... (up to " + std::to_string(max_instances) + ") or threads=N,N,... (up to " +
                                   std::to_string(max_threads) + "), at most " + std::to_string(max_sweep_points) + " points";

bool parse_u32(const std::string& s, std::uint32_t& out, std::uint32_t min_value) {
    std::uint64_t v = 0;
    auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size() || v < min_value || v > 0xffffffffull) return false;
    out = static_cast<std::uint32_t>(v);
    return true;
}

bool parse_size(const std::string& s, std::uint32_t& w, std::uint32_t& h) {
    const std::size_t x = s.find('x');
    if (x == std::string::npos) return false;
    return parse_u32(s.substr(0, x), w, 1) && parse_u32(s.substr(x + 1), h, 1) && w <= max_side && h <= max_side;
}

}  // namespace

std::string usage() {
    return R"(usage: pacemark [flags]

Renders the Pacemark scene (a crowd of boxes around a turning camera) and reports how fast.

  --backend NAME      backend to render with: gl (default), vk, null; see --list-backends;
                      a list (gl,vk) renders on each, frames interleaved, timed to completion;
                      an entry NAME:CONTEXT picks its context (gl,gl:zink,vk)
  --context NAME      gl: osmesa (default), egl, zink (GL over Vulkan) or glfw (a window); vk: glfw
  --device N|NAME     backend device (backend-specific)
  --instances N       number of instances (default: 8000)
  --frames N          measured frames (default: 100)
  --warmup N          frames rendered before measuring (default: 5)
  --size WxH          default target size (default: 1280x720)
  --scene NAME        pacemark (default: the crowd on a cubic grid around a turning camera),
                      showcase (the crowd on a textured ground under a sky box, a
                      shadow map, glass and two-pass coated boxes, a post pass and a HUD;
                      with --context glfw, keys 1-6 turn passes on and off, R reloads
                      the --config file, Esc quits) or crowd (--instances agents, default
                      10,000, walking on a ground plane: tinted, in two material variants,
                      with LOD levels and a far impostor; with --context glfw, L turns LOD
                      on and off, F freezes the crowd, C shows the levels as colours)
  --lod on|off|colors the crowd's levels of detail (default on); off draws every agent at
                      level 0; colors tints each agent by its level (red, green, blue: the impostor)
  --lod-pixels A,B    the crowd's LOD thresholds: the projected size in pixels below which an
                      agent leaves mesh level 0 and 1 (default 250,100; level 2 is the impostor)
  --buildings N       the crowd scene: an N x N grid of buildings over the ground (default 0,
                      up to 64), occluders for --occlusion on; the agents walk through them
  --impostor-views N  views around the vertical axis in the impostor atlas (default 64, 1 to 64)
  --impostor-elevations N
                      rows of those views, 12 degrees apart from the horizon up (default 3, to 8)
  --camera still|orbit the crowd's camera: still at the ground's edge (default) or circling
  --freeze            the crowd stands still (no update stage)
  --animation on|off  the crowd's agents walk and idle with their own clips and phases (default
                      on), or stand in their bind pose, drawn unskinned (off)
  --shading lambert|pbr
                      the crowd's agents: Lambert of their materials' colours (default), or
                      their glTF materials as they mean them (metallic-roughness: textures,
                      normal maps, alpha modes; the impostor baked for it too)
  --show-skeleton     draw the crowd's joints as lines over the agents
  --bake-rate HZ      palette frames sampled per clip second (default 30, up to 240)
  --config FILE.json  the showcase's passes and targets (shadow_map, sky_box, world, post,
                      hud, clear, debug_bounds); a mistake is reported with its line; the
                      file is reloaded when it changes, and a bad edit keeps the running one
  --mesh PATH         draw this mesh (.obj, .gltf or .glb) instead of the box, scaled to fit
                      a grid cell; in the crowd scene, the agent (a skinned glTF walks and
                      idles with its clips named walk and idle, or its first clip)
  --out PATH.png      write the last frame as PNG (backends that draw pixels)
  --report PATH.json  write the report as JSON
  --dump-stream PATH  write the last frame's command stream as text
  --capture DIR       write the last frame whole (every resource it uses and its stream, and
                      its image as DIR/frame.png) for pace-replay to draw on any backend
  --trace PATH.json   write the measured frames as Chrome trace events (Perfetto,
                      chrome://tracing): CPU zones per thread, GPU passes on their own track
  --sweep KEY=A,B,... run every point: instances=1000,8000,... or threads=1,2,...; writes
                      the report (default pacemark-sweep.json) with .csv and .svg beside it
  --mode MODE         pace (default), or a hand-written gl or vk baseline: ideal (one
                      instanced draw per face colour) or naive (one draw per instance and
                      face, the transform a uniform on gl, a push constant on vk)
  --compare           run pace, ideal and naive interleaved in one process (gl or vk);
                      every frame is timed to completion; the report adds "compare"
  --threads N         worker threads for cull, key, sort and encode (default: all cores)
  --pipeline MODE     serial (default): the backend executes each frame on the calling
                      thread; threaded: a render thread executes frame N while frame N+1
                      is built (two frames in flight); headless contexts only;
                      serial,threaded: both in one process, alternating blocks of 10 frames
  --intermediary JOBS intermediary submission: hand the commands encoded so far to the
                      backend each time JOBS more jobs are encoded, at the next draw-range
                      boundary (default 0: the frame goes over whole)
  --sort ALGORITHM    radix (default), or the baselines std (std::sort) and tbb
                      (tbb::parallel_sort)
  --culling cpu|gpu   where the crowd scene's instance sets are culled: cpu (default, the
                      render queue) or gpu (a compute pass culls, picks levels and compacts
                      them; indirect draws; counts in the report come a few frames late)
  --occlusion on|off  with --culling gpu: occlusion culling too (default off): instances
                      hidden behind what the frame drew first (the crowd scene's buildings)
                      are not drawn; two passes around a depth pyramid; same image
  --devices N         the pacemark grid (or the crowd scene) drawn by N devices (1 to 16) in this process, each
                      a backend on a render thread of its own, composited into one frame;
                      measured beside one device in the same run, the last frames compared
  --split HOW         with --devices: sort-last (default: each device a slab of the grid,
                      the frames depth-composited) or sort-first (each a column of the
                      frame, culled against it; the tiles put together)
  --distributed HOW   under mpirun -np N (1 to 16 ranks): each rank draws its share of the
                      pacemark grid or the crowd scene on its own backend, composited on
                      rank 0 over MPI: sort-last (slabs of the instances; binary swap, or
                      direct send where N is not a power of two) or sort-first (columns of
                      the frame, gathered); frames pipelined; rank 0 also draws the scene
                      alone, for the ratio and the image the frame must equal (builds with MPI)
  --timeout SECONDS   with --distributed: every exchange's deadline (default 60; building the
                      scene, ten times it); a rank that does not answer in time is named and
                      the run ends on every rank
  --fault WHAT        with --distributed, to try the failure paths: RANK:create (its backend
                      fails), RANK:die@FRAME (killed there) or RANK:hang@FRAME (stops answering)
  --gpu-timers on|off timestamp queries per pass (default on; on lavapipe each one waits for
                      the rasterizer, which costs about a millisecond per pass)
  --soak MINUTES      render for MINUTES (or --frames frames, when given, whichever comes
                      first) through the validating layer, sampling resident memory and the
                      live object counts; the verdict says whether either grew after warm-up
  --validate          wrap the backend in Pace's validating layer: every call and command
                      checked (handles, ranges, pass state, limits) before the backend sees it
  --resubmit          submit the whole crowd again every frame, as the thesis's loop does (the
                      list cleared, every instance submitted: the resubmit stage, part of
                      the frame); the default submits it once and keeps the list
  --precompiled       submit the crowd once as a precompiled list: culled each frame, drawn
                      in its stored order, never keyed or sorted
  --memory-budget SIZE the most memory a loaded file (its parse, images and mesh) and a
                      backend (its buffers, textures and targets) may each hold, e.g. 512M or
                      2G (default: 1/32 of physical memory, at least 256M); past it the input
                      is refused, naming what it would cost
  --quiet             no summary on stdout
  --list-backends     list the backends and what works here, then exit
  --help              this text

Exit status: 0 success, 1 run-time failure (mesh, device, output), 2 bad command line.
)";
}

// "instances=1000,8000" -> key and values (positive, at least one).
bool parse_sweep(const std::string& v, std::string& key, std::vector<std::uint32_t>& values) {
    const std::size_t eq = v.find('=');
    if (eq == std::string::npos) return false;
    key = v.substr(0, eq);
    if (key != "instances" && key != "threads") return false;
    values.clear();
    std::size_t at = eq + 1;
    while (at <= v.size()) {
        const std::size_t comma = std::min(v.find(',', at), v.size());
        std::uint32_t n = 0;
        if (!parse_u32(v.substr(at, comma - at), n, 1)) return false;
        if (key == "threads" && n > max_threads) return false;
        if (key == "instances" && n > max_instances) return false;
        values.push_back(n);
        if (values.size() > max_sweep_points) return false;
        at = comma + 1;
    }
    return !values.empty();
}

parse_outcome parse_options(const std::vector<std::string>& args) {
    options o;
    using setter = std::function<bool(const std::string&)>;
    const std::map<std::string, std::pair<setter, std::string>> valued = {
        {"--backend", {[&](const std::string& v) {
                           o.backend = v;
                           return !v.empty() && std::count(v.begin(), v.end(), ',') < max_backends;
                       },
                       "a backend name, or a list of at most " + std::to_string(max_backends)}},
        {"--memory-budget", {[&](const std::string& v) {
                                 auto bytes = parse_bytes(v);
                                 if (bytes) o.memory_budget = *bytes;
                                 return bytes.ok() && *bytes >= (16ull << 20);
                             },
                             "a size of at least 16M, e.g. 512M or 2G"}},
        {"--context", {[&](const std::string& v) { o.context = v; return !v.empty(); }, "a context name"}},
        {"--device", {[&](const std::string& v) { o.device = v; return !v.empty(); }, "a device index or name"}},
        {"--instances", {[&](const std::string& v) { o.instances_given = true; return parse_u32(v, o.instances, 1) && o.instances <= max_instances; },
                         instances_expected}},
        {"--frames", {[&](const std::string& v) { return o.frames_given = parse_u32(v, o.frames, 1); }, "a positive integer"}},
        {"--soak", {[&](const std::string& v) {
                        char* end = nullptr;
                        o.soak_minutes = std::strtod(v.c_str(), &end);
                        return !v.empty() && end == v.c_str() + v.size() && o.soak_minutes > 0 && o.soak_minutes <= 24 * 60;
                    },
                    "minutes, above 0 and at most 1440"}},
        {"--devices", {[&](const std::string& v) { return parse_u32(v, o.devices, 1) && o.devices <= 16; }, "1 to 16"}},
        {"--split", {[&](const std::string& v) {
                         o.split = v;
                         o.split_given = true;
                         return v == "sort-last" || v == "sort-first";
                     },
                     "sort-last or sort-first"}},
        {"--distributed", {[&](const std::string& v) { o.distributed = v; return v == "sort-last" || v == "sort-first"; },
                           "sort-last or sort-first"}},
        {"--timeout", {[&](const std::string& v) {
                           char* end = nullptr;
                           o.timeout_s = std::strtod(v.c_str(), &end);
                           return !v.empty() && end == v.c_str() + v.size() && o.timeout_s >= 0.1 && o.timeout_s <= 3600;
                       },
                       "seconds, from 0.1 to 3600"}},
        {"--fault", {[&](const std::string& v) {
                         // RANK:create, RANK:die@FRAME or RANK:hang@FRAME
                         const std::size_t colon = v.find(':');
                         std::uint32_t r = 0;
                         if (colon == std::string::npos || !parse_u32(v.substr(0, colon), r, 0) || r >= 16) return false;
                         o.fault_rank = int(r);
                         const std::string what = v.substr(colon + 1);
                         if (what == "create") return o.fault_kind = what, true;
                         const std::size_t at = what.find('@');
                         if (at == std::string::npos) return false;
                         o.fault_kind = what.substr(0, at);
                         std::uint32_t f = 0;
                         if (!parse_u32(what.substr(at + 1), f, 0)) return false;
                         o.fault_frame = f;
                         return o.fault_kind == "die" || o.fault_kind == "hang";
                     },
                     "RANK:create, RANK:die@FRAME or RANK:hang@FRAME"}},
        {"--warmup", {[&](const std::string& v) { return parse_u32(v, o.warmup, 0); }, "a non-negative integer"}},
        {"--size", {[&](const std::string& v) { return parse_size(v, o.width, o.height); }, size_expected}},
        {"--scene", {[&](const std::string& v) { o.scene = v; return v == "pacemark" || v == "showcase" || v == "crowd"; },
                     "pacemark, showcase or crowd"}},
        {"--lod", {[&](const std::string& v) {
                       o.lod = v != "off";
                       o.lod_colors = v == "colors";
                       return v == "on" || v == "off" || v == "colors";
                   },
                   "on, off or colors"}},
        {"--lod-pixels", {[&](const std::string& v) {
                              o.lod_pixels.clear();
                              std::size_t at = 0;
                              while (at <= v.size()) {
                                  const std::size_t comma = std::min(v.find(',', at), v.size());
                                  const std::string part = v.substr(at, comma - at);
                                  char* end = nullptr;
                                  const float f = std::strtof(part.c_str(), &end);
                                  if (part.empty() || end != part.c_str() + part.size() || !(f > 0.0f && f < 1e6f)) return false;
                                  if (!o.lod_pixels.empty() && !(f < o.lod_pixels.back())) return false;
                                  o.lod_pixels.push_back(f);
                                  at = comma + 1;
                              }
                              return o.lod_pixels.size() == 2;
                          },
                          "two decreasing pixel sizes, e.g. 250,100"}},
        {"--buildings", {[&](const std::string& v) { return parse_u32(v, o.buildings, 0) && o.buildings <= 64; },
                         "a count from 0 to 64"}},
        {"--impostor-views", {[&](const std::string& v) { return parse_u32(v, o.impostor_views, 1) && o.impostor_views <= 64; },
                              "a view count from 1 to 64"}},
        {"--impostor-elevations", {[&](const std::string& v) {
                                       return parse_u32(v, o.impostor_elevations, 1) && o.impostor_elevations <= 8;
                                   },
                                   "a row count from 1 to 8"}},
        {"--animation", {[&](const std::string& v) { o.animation = v == "on"; return v == "on" || v == "off"; }, "on or off"}},
        {"--shading", {[&](const std::string& v) { o.shading = v; return v == "lambert" || v == "pbr"; }, "lambert or pbr"}},
        {"--bake-rate", {[&](const std::string& v) {
                             char* end = nullptr;
                             o.bake_rate = std::strtof(v.c_str(), &end);
                             return !v.empty() && end == v.c_str() + v.size() && o.bake_rate >= 1.0f && o.bake_rate <= 240.0f;
                         },
                         "frames per second from 1 to 240"}},
        {"--camera", {[&](const std::string& v) { o.orbit = v == "orbit"; return v == "still" || v == "orbit"; },
                      "still or orbit"}},
        {"--config", {[&](const std::string& v) { o.config = v; return !v.empty(); }, "a path to a .json file"}},
        {"--mesh", {[&](const std::string& v) { o.mesh = v; return !v.empty(); }, "a path to an .obj, .gltf or .glb file"}},
        {"--out", {[&](const std::string& v) { o.out = v; return !v.empty(); }, "a path to a .png file"}},
        {"--report", {[&](const std::string& v) { o.report = v; return !v.empty(); }, "a path to a .json file"}},
        {"--dump-stream", {[&](const std::string& v) { o.dump_stream = v; return !v.empty(); }, "a path"}},
        {"--capture", {[&](const std::string& v) { o.capture = v; return !v.empty(); }, "a folder"}},
        {"--trace", {[&](const std::string& v) { o.trace = v; return !v.empty(); }, "a path to a .json file"}},
        {"--sweep", {[&](const std::string& v) { return parse_sweep(v, o.sweep_key, o.sweep_values); },
                     sweep_expected}},
        {"--gpu-timers", {[&](const std::string& v) { o.gpu_timers = v == "on"; return v == "on" || v == "off"; },
                          "on or off"}},
        {"--threads", {[&](const std::string& v) { return parse_u32(v, o.threads, 1) && o.threads <= max_threads; },
                       "a thread count from 1 to 1024"}},
        {"--sort", {[&](const std::string& v) { o.sort = v; return v == "radix" || v == "std" || v == "tbb"; },
                    "radix, std or tbb"}},
        {"--culling", {[&](const std::string& v) { o.culling = v; return v == "cpu" || v == "gpu"; }, "cpu or gpu"}},
        {"--occlusion", {[&](const std::string& v) { o.occlusion = v == "on"; return v == "on" || v == "off"; },
                         "on or off"}},
        {"--intermediary", {[&](const std::string& v) { return parse_u32(v, o.intermediary, 0); },
                            "a job count (0: off)"}},
        {"--pipeline", {[&](const std::string& v) {
                            o.pipeline = v;
                            return v == "serial" || v == "threaded" || v == "serial,threaded" || v == "threaded,serial";
                        },
                        "serial, threaded or serial,threaded"}},
        {"--mode", {[&](const std::string& v) { o.mode = v; return v == "pace" || v == "ideal" || v == "naive"; },
                    "pace, ideal or naive"}},
    };
    const std::map<std::string, bool*> switches = {
        {"--list-backends", &o.list_backends}, {"--help", &o.help}, {"-h", &o.help}, {"--quiet", &o.quiet},
        {"--validate", &o.validate},
        {"--resubmit", &o.resubmit},
        {"--precompiled", &o.precompiled},
        {"--freeze", &o.freeze},
        {"--show-skeleton", &o.show_skeleton},
        {"--compare", &o.compare}};

    for (std::size_t i = 0; i < args.size(); ++i) {
        std::string flag = args[i];
        std::optional<std::string> value;
        if (const std::size_t eq = flag.find('='); flag.rfind("--", 0) == 0 && eq != std::string::npos) {
            value = flag.substr(eq + 1);
            flag = flag.substr(0, eq);
        }
        if (auto s = switches.find(flag); s != switches.end()) {
            if (value) return {std::nullopt, "flag '" + flag + "' takes no value"};
            *s->second = true;
            continue;
        }
        auto f = valued.find(flag);
        if (f == valued.end()) return {std::nullopt, "unknown flag '" + args[i] + "'"};
        if (!value) {
            if (i + 1 >= args.size()) return {std::nullopt, "flag '" + flag + "' needs a value: " + f->second.second};
            value = args[++i];
        }
        if (!f->second.first(*value))
            return {std::nullopt, "flag '" + flag + "' expects " + f->second.second + ", got '" + *value + "'"};
    }
    if (o.split_given && o.devices < 2) return {std::nullopt, "flag '--split' shares the frame between devices: add '--devices N' (N >= 2)"};
    if (o.devices > 1 && (o.scene == "showcase" || o.compare || o.mode != "pace" || !o.sweep_key.empty() || o.soak_minutes > 0 ||
                          o.backend.find(',') != std::string::npos || o.pipeline != "serial" || !o.capture.empty() ||
                          !o.trace.empty() || o.culling != "cpu" || o.resubmit || o.precompiled))
        return {std::nullopt, "flag '--devices' draws the pacemark grid or the crowd scene on several devices (each on its own "
                              "render thread); drop --scene showcase, --compare, --mode, --sweep, --soak, --pipeline, --capture, --trace, --culling, "
                              "--resubmit, --precompiled and backend lists"};
    if (!o.distributed.empty() && (o.devices > 1 || o.scene == "showcase" || o.compare || o.mode != "pace" ||
                                   !o.sweep_key.empty() || o.soak_minutes > 0 || o.backend.find(',') != std::string::npos ||
                                   o.pipeline != "serial" || !o.capture.empty() || !o.trace.empty() || o.culling != "cpu" ||
                                   o.resubmit || o.precompiled))
        return {std::nullopt, "flag '--distributed' draws the pacemark grid or the crowd scene over MPI ranks; drop "
                              "--devices, --compare, --mode, --sweep, --soak, --pipeline, --capture, --trace, --culling, "
                              "--resubmit, --precompiled, backend lists and --scene showcase"};
    if (o.distributed.empty() && o.fault_rank >= 0)
        return {std::nullopt, "flag '--fault' injects a failure into a distributed run: add '--distributed sort-last|sort-first'"};
    if (o.occlusion && o.culling != "gpu")
        return {std::nullopt, "flag '--occlusion on' culls the GPU-culled sets: it needs --culling gpu"};
    if (o.backend.find(',') != std::string::npos && (o.compare || o.mode != "pace" || !o.out.empty()))
        return {std::nullopt, "flag '--backend' with a list takes neither --compare, --mode nor --out"};
    if ((o.mode != "pace" || o.compare) && o.backend != "gl" && o.backend != "vk")
        return {std::nullopt, "flag '" + std::string(o.compare ? "--compare" : "--mode") +
                                  "' needs --backend gl or vk: the hand-written baselines are GL and Vulkan code"};
    if (!o.sweep_key.empty() && (o.compare || o.mode != "pace" || o.backend.find(',') != std::string::npos || !o.out.empty()))
        return {std::nullopt, "flag '--sweep' measures the pace mode on one backend; drop --compare, --mode, --out and backend lists"};
    if (!o.trace.empty() && (o.compare || o.mode != "pace" || o.backend.find(',') != std::string::npos))
        return {std::nullopt, "flag '--trace' traces the pace mode on one backend; drop --compare, --mode and backend lists"};
    if ((o.resubmit || o.precompiled) && (o.scene == "showcase" || o.mode != "pace" || o.compare))
        return {std::nullopt, std::string("flag '") + (o.resubmit ? "--resubmit" : "--precompiled") +
                                  "' changes how the pacemark scene's crowd reaches Pace's renderer; drop --scene showcase, "
                                  "--mode and --compare"};
    for (const std::string& a : args)
        if (o.scene != "crowd" && (a.rfind("--lod", 0) == 0 || a.rfind("--camera", 0) == 0 || a == "--freeze" ||
                                   a.rfind("--animation", 0) == 0 || a == "--show-skeleton" || a.rfind("--bake-rate", 0) == 0 ||
                                   a.rfind("--impostor-", 0) == 0))
            return {std::nullopt, "flag '" + a.substr(0, a.find('=')) + "' belongs to the crowd scene; add '--scene crowd'"};
    if (o.scene == "crowd" && (o.compare || o.mode != "pace" || o.resubmit || o.precompiled))
        return {std::nullopt, "flag '--scene crowd' draws an instance set; the baselines, --resubmit and --precompiled "
                              "measure the pacemark scene, so drop --compare, --mode, --resubmit and --precompiled"};
    if (o.scene == "crowd" && !o.instances_given) o.instances = 10'000;
    if (o.resubmit && o.precompiled)
        return {std::nullopt, "flags '--resubmit' and '--precompiled' exclude each other: a precompiled list is submitted once"};
    if (!o.config.empty() && o.scene != "showcase")
        return {std::nullopt, "flag '--config' configures the showcase's passes; add '--scene showcase'"};
    if (o.scene == "showcase" && (o.compare || o.mode != "pace" || !o.sweep_key.empty()))
        return {std::nullopt, "flag '--scene showcase' renders the showcase; the baselines and sweeps measure the "
                              "pacemark scene, so drop --compare, --mode and --sweep"};
    if (o.soak_minutes > 0 && (o.compare || o.mode != "pace" || !o.sweep_key.empty() || o.backend.find(',') != std::string::npos ||
                               o.pipeline.find(',') != std::string::npos || !o.trace.empty()))
        return {std::nullopt, "flag '--soak' runs one backend and one pipeline; drop --compare, --mode, --sweep, --trace and lists"};
    if (o.compare && o.mode != "pace") return {std::nullopt, "flag '--compare' runs every mode; drop '--mode'"};
    if (!o.capture.empty() && (o.compare || o.mode != "pace" || !o.sweep_key.empty() || o.backend.find(',') != std::string::npos ||
                               o.pipeline.find(',') != std::string::npos || o.soak_minutes > 0))
        return {std::nullopt, "flag '--capture' captures one run's last frame; drop --compare, --mode, --sweep, --soak and lists"};
    if (o.pipeline.find(',') != std::string::npos &&
        (o.compare || o.mode != "pace" || o.backend.find(',') != std::string::npos || !o.sweep_key.empty() ||
         !o.trace.empty() || !o.out.empty()))
        return {std::nullopt, "flag '--pipeline' with both pipelines compares them on one backend; drop --compare, --mode, "
                              "--sweep, --trace, --out and backend lists"};
    return {o, {}};
}

}  // namespace pace::pacemark
