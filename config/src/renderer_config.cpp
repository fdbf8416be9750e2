#include "pace/config/renderer_config.hpp"

#include "pace/base/budget.hpp"
#include "pace/device/memory_ledger.hpp"
#include "pace/device/render_target.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <set>

#include "pace/config/json_lines.hpp"
#include "pace/stream/commands.hpp"
#include "pace/base/file_io.hpp"
#include "pace/frame/material.hpp"

namespace pace::config {

namespace {

using json = nlohmann::ordered_json;

// Walks the parsed document in text order, giving each key its line.
class reader {
public:
    reader(std::string_view text, std::string_view source) : lines_(key_lines(text)), source_(source) {}

    // The line of the next key in document order.
    int next_key_line() { return next_ < lines_.size() ? lines_[next_++] : 0; }
    error fail(int line, const std::string& what) const {
        return {log_code::parse_error, std::string(source_) + ":" + std::to_string(line) + ": " + what};
    }

    result<glm::vec4> colour(const json& v, int line, const std::string& where) const {
        if (!v.is_array() || v.size() < 3 || v.size() > 4)
            return fail(line, where + " must be [r, g, b] or [r, g, b, a], got " + v.dump());
        glm::vec4 c{0, 0, 0, 1};
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (!v[i].is_number() || !(v[i].get<double>() >= 0.0 && v[i].get<double>() <= 1.0))
                return fail(line, where + " must hold numbers from 0 to 1, got " + v.dump());
            c[int(i)] = v[i].get<float>();
        }
        return c;
    }

private:
    std::vector<int> lines_;
    std::size_t next_ = 0;
    std::string_view source_;
};

result<texture_format> format_of(const std::string& s) {
    if (s == "rgba8") return texture_format::rgba8;
    if (s == "srgb8_alpha8") return texture_format::srgb8_alpha8;
    return make_error(log_code::invalid_argument, "");
}

result<pass_type> type_of(const std::string& s) {
#define PACE_PASS_TYPE_OF(name) \
    if (s == #name) return pass_type::name;
    PACE_PASS_TYPES(PACE_PASS_TYPE_OF)
#undef PACE_PASS_TYPE_OF
    return make_error(log_code::invalid_argument, "");
}

result<target_config> read_target(reader& rd, const json& t, int line, std::size_t index) {
    const std::string where = "target " + std::to_string(index + 1);
    if (!t.is_object()) return rd.fail(line, where + " must be an object, got " + t.dump());
    target_config out{.line = line};
    for (const auto& [key, v] : t.items()) {
        const int at = rd.next_key_line();
        if (key == "name") {
            if (!v.is_string() || v.get<std::string>().empty()) return rd.fail(at, where + ": 'name' must be a non-empty string");
            out.name = v.get<std::string>();
        } else if (key == "width" || key == "height") {
            if (!v.is_number_unsigned() || v.get<std::uint64_t>() == 0 || v.get<std::uint64_t>() > 16384)
                return rd.fail(at, where + ": '" + key + "' must be a whole number from 1 to 16384, got " + v.dump());
            (key == "width" ? out.width : out.height) = v.get<std::uint32_t>();
        } else if (key == "scale") {
            // At least 1/64: a smaller scale (5e-324 reads as a float of 0) leaves a target of no pixels.
            if (!v.is_number() || !(v.get<double>() >= 1.0 / 64 && v.get<double>() <= 4.0))
                return rd.fail(at, where + ": 'scale' must be a number from 1/64 (0.015625) to 4, got " + v.dump());
            out.scale = v.get<float>();
        } else if (key == "format") {
            auto f = v.is_string() ? format_of(v.get<std::string>()) : result<texture_format>(make_error(log_code::invalid_argument, ""));
            if (!f) return rd.fail(at, where + ": 'format' must be \"rgba8\" or \"srgb8_alpha8\", got " + v.dump());
            out.format = *f;
        } else {
            return rd.fail(at, where + ": unknown key '" + key + "' (known: name, width, height, scale, format)");
        }
    }
    if (out.name.empty()) return rd.fail(line, where + " has no 'name'");
    if ((out.width == 0) != (out.height == 0)) return rd.fail(line, where + " '" + out.name + "' needs both 'width' and 'height', or neither");
    return out;
}

result<pass_config> read_pass(reader& rd, const json& p, int line, std::size_t index) {
    const std::string where = "pass " + std::to_string(index + 1);
    if (!p.is_object()) return rd.fail(line, where + " must be an object, got " + p.dump());
    pass_config out{.line = line};
    bool typed = false;
    std::vector<std::pair<std::string, int>> sky_keys;
    int color_line = 0, clear_line = 0, clear_color_line = 0, target_line = 0, source_line = 0;
    // Options of one or two pass types only: which, and where each was given.
    struct owned_key {
        std::string key;
        int line;
        std::vector<pass_type> owners;
    };
    std::vector<owned_key> owned;
    auto number = [&](const json& v, int at, const std::string& key, double lo, double hi) -> result<float> {
        if (!v.is_number() || !(v.get<double>() >= lo && v.get<double>() <= hi))
            return rd.fail(at, where + ": '" + key + "' must be a number from " + json(lo).dump() + " to " + json(hi).dump() +
                                   ", got " + v.dump());
        return v.get<float>();
    };
    for (const auto& [key, v] : p.items()) {
        const int at = rd.next_key_line();
        if (key == "type") {
            auto t = v.is_string() ? type_of(v.get<std::string>()) : result<pass_type>(make_error(log_code::invalid_argument, ""));
            if (!t)
                return rd.fail(at, where + ": unknown pass type " + v.dump() +
                                       " (known: " + pass_type_names() + ")");
            out.type = *t;
            typed = true;
        } else if (key == "name") {
            if (!v.is_string() || v.get<std::string>().empty()) return rd.fail(at, where + ": 'name' must be a non-empty string");
            out.name = v.get<std::string>();
        } else if (key == "enabled") {
            if (!v.is_boolean()) return rd.fail(at, where + ": 'enabled' must be true or false, got " + v.dump());
            out.enabled = v.get<bool>();
        } else if (key == "target") {
            if (!v.is_string()) return rd.fail(at, where + ": 'target' must be a target's name, got " + v.dump());
            out.target = v.get<std::string>();
            target_line = at;
        } else if (key == "clear") {
            if (!v.is_array()) return rd.fail(at, where + ": 'clear' must be a list of \"color\" and \"depth\", got " + v.dump());
            std::uint32_t flags = 0;
            for (const json& f : v) {
                if (f == "color") flags |= clear_color_bit;
                else if (f == "depth") flags |= clear_depth_bit;
                else return rd.fail(at, where + ": 'clear' holds " + f.dump() + "; it takes \"color\" and \"depth\"");
            }
            out.clear_flags = flags;
            clear_line = at;
        } else if (key == "clear_color") {
            auto c = rd.colour(v, at, where + ": 'clear_color'");
            if (!c) return c.err();
            out.clear_color = *c;
            clear_color_line = at;
        } else if (key == "color") {
            auto c = rd.colour(v, at, where + ": 'color'");
            if (!c) return c.err();
            out.color = *c;
            color_line = at;
        } else if (key == "zenith" || key == "horizon" || key == "ground") {
            auto c = rd.colour(v, at, where + ": '" + key + "'");
            if (!c) return c.err();
            (key == "zenith" ? out.zenith : key == "horizon" ? out.horizon : out.ground) = *c;
            sky_keys.emplace_back(key, at);
        } else if (key == "contexts") {
            std::uint8_t bits = 0;
            if (!v.is_array() || v.empty())
                return rd.fail(at, where + ": 'contexts' must be a non-empty list of material contexts, got " + v.dump());
            for (const json& c : v) {
                auto ctx = c.is_string() ? material_context::from_name(c.get<std::string>()) : std::nullopt;
                if (!ctx) return rd.fail(at, where + ": 'contexts' holds " + c.dump() + "; the material contexts are \"world\" and \"shadow\"");
                bits |= material_context::bit(*ctx);
            }
            out.contexts = bits;
            owned.push_back({key, at, {pass_type::world, pass_type::shadow_map}});
        } else if (key == "size") {
            if (!v.is_number_unsigned() || v.get<std::uint64_t>() < 16 || v.get<std::uint64_t>() > 8192)
                return rd.fail(at, where + ": 'size' must be a whole number of texels from 16 to 8192, got " + v.dump());
            out.size = v.get<std::uint32_t>();
            owned.push_back({key, at, {pass_type::shadow_map}});
        } else if (key == "direction") {
            if (!v.is_array() || v.size() != 3 || !v[0].is_number() || !v[1].is_number() || !v[2].is_number())
                return rd.fail(at, where + ": 'direction' must be [x, y, z], got " + v.dump());
            for (const json& c : v)
                if (!(std::fabs(c.get<double>()) <= 1e6))
                    return rd.fail(at, where + ": 'direction' must hold numbers from -1e6 to 1e6, got " + v.dump());
            const glm::vec3 d{v[0].get<float>(), v[1].get<float>(), v[2].get<float>()};
            if (glm::length(d) < 1e-6f) return rd.fail(at, where + ": 'direction' must not be [0, 0, 0]");
            out.direction = d;
            owned.push_back({key, at, {pass_type::shadow_map}});
        } else if (key == "source") {
            if (!v.is_string() || v.get<std::string>().empty()) return rd.fail(at, where + ": 'source' must be a target's name, got " + v.dump());
            out.source = v.get<std::string>();
            source_line = at;
            owned.push_back({key, at, {pass_type::post}});
        } else if (key == "exposure" || key == "glow_strength" || key == "glow_threshold" || key == "glow_step") {
            const bool step = key == "glow_step";
            auto n = number(v, at, key, key == "exposure" ? 0.01 : step ? 1.0 : 0.0, key == "exposure" ? 16.0 : step ? 16.0 : 4.0);
            if (!n) return n.err();
            (key == "exposure" ? out.exposure : key == "glow_strength" ? out.glow_strength
                                            : key == "glow_threshold"  ? out.glow_threshold
                                                                       : out.glow_step) = *n;
            owned.push_back({key, at, {pass_type::post}});
        } else {
            return rd.fail(at, where + ": unknown key '" + key +
                                   "' (known: type, name, enabled, target, clear, clear_color, zenith, horizon, ground, color, "
                                   "contexts, size, direction, source, exposure, glow_strength, glow_threshold, glow_step)");
        }
    }
    if (!typed) return rd.fail(line, where + " has no 'type' (" + pass_type_names(", ", " or ") + ")");
    for (const owned_key& k : owned)
        if (std::find(k.owners.begin(), k.owners.end(), out.type) == k.owners.end()) {
            std::string owners;
            for (pass_type o : k.owners) owners += (owners.empty() ? "" : " or ") + std::string(to_string(o));
            return rd.fail(k.line, where + ": '" + k.key + "' is a " + owners + " option, not " + std::string(to_string(out.type)) + "'s");
        }
    if (out.type == pass_type::post && out.source.empty())
        return rd.fail(line, where + ": a post pass needs a 'source', the target it reads");
    if (out.type == pass_type::post && out.source == out.target)
        return rd.fail(source_line, where + ": a post pass cannot read the target it draws into ('" + out.source + "')");
    if (out.type == pass_type::shadow_map && target_line)
        return rd.fail(target_line, where + ": a shadow_map draws into its own depth-only target; it takes no 'target'");
    if (out.type != pass_type::sky_box && !sky_keys.empty())
        return rd.fail(sky_keys.front().second, where + ": '" + sky_keys.front().first + "' is a sky_box option, not " +
                                                     std::string(to_string(out.type)) + "'s");
    // Passes that draw over the frame clear nothing; only world and clear passes take a colour.
    const bool draws_over = out.type == pass_type::hud || out.type == pass_type::debug_bounds ||
                            out.type == pass_type::post || out.type == pass_type::shadow_map;
    if (draws_over && clear_line)
        return rd.fail(clear_line, where + ": 'clear' is not a " + std::string(to_string(out.type)) + " option: " +
                                       (out.type == pass_type::shadow_map ? "it clears its own depth each frame"
                                        : out.type == pass_type::post     ? "it writes every pixel"
                                                                          : "it draws over what earlier passes drew"));
    if ((draws_over || out.type == pass_type::sky_box) && clear_color_line)
        return rd.fail(clear_color_line, where + ": 'clear_color' is not a " + std::string(to_string(out.type)) + " option");
    if (out.type != pass_type::debug_bounds && color_line)
        return rd.fail(color_line, where + ": 'color' is a debug_bounds option, not " + std::string(to_string(out.type)) + "'s");
    if (out.name.empty()) out.name = std::string(to_string(out.type));
    return out;
}

}  // namespace

std::string_view to_string(pass_type t) {
    switch (t) {
#define PACE_PASS_TYPE_NAME(name) \
    case pass_type::name: return #name;
        PACE_PASS_TYPES(PACE_PASS_TYPE_NAME)
#undef PACE_PASS_TYPE_NAME
    }
    return "unknown";
}

std::string pass_type_names(std::string_view separator, std::string_view last) {
    static constexpr std::string_view names[] = {
#define PACE_PASS_TYPE_STRING(name) #name,
        PACE_PASS_TYPES(PACE_PASS_TYPE_STRING)
#undef PACE_PASS_TYPE_STRING
    };
    std::string out;
    for (std::size_t i = 0; i < std::size(names); ++i) {
        if (i > 0) out += i + 1 == std::size(names) ? last : separator;
        out += names[i];
    }
    return out;
}

const target_config* renderer_config::find_target(std::string_view name) const {
    for (const target_config& t : targets)
        if (t.name == name) return &t;
    return nullptr;
}

const pass_config* renderer_config::find_pass(std::string_view name) const {
    for (const pass_config& p : passes)
        if (p.name == name) return &p;
    return nullptr;
}

result<renderer_config> parse_renderer_config(std::string_view text, std::string_view source) {
    if (text.size() > max_config_bytes)
        return make_error(log_code::input_too_large, std::string(source) + ": the configuration is " + std::to_string(text.size()) +
                                                         " bytes; the limit is " + std::to_string(max_config_bytes));
    // nlohmann-json parses nesting by recursion: bound it before it can exhaust the stack.
    if (auto deep = first_too_deep(text, max_config_depth))
        return make_error(log_code::nesting_too_deep, std::string(source) + ":" + std::to_string(line_of(text, *deep)) +
                                                          ": nested deeper than " + std::to_string(max_config_depth) +
                                                          " levels; a configuration needs a handful");
    json doc;
    try {
        doc = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        return make_error(log_code::parse_error, std::string(source) + ":" + std::to_string(line_of(text, e.byte > 0 ? e.byte - 1 : 0)) +
                                                     ": malformed JSON: " + e.what());
    } catch (const json::exception& e) {
        // A number too large for a double (1e309) and the like.
        return make_error(log_code::number_out_of_range, std::string(source) + ": " + e.what());
    }
    reader rd(text, source);
    if (!doc.is_object()) return rd.fail(1, "the configuration must be a JSON object, got " + std::string(doc.type_name()));
    renderer_config out;
    bool has_passes = false;
    for (const auto& [key, v] : doc.items()) {
        const int at = rd.next_key_line();
        if (key == "targets") {
            if (!v.is_array()) return rd.fail(at, "'targets' must be a list of targets");
            for (std::size_t i = 0; i < v.size(); ++i) {
                auto t = read_target(rd, v[i], at, i);
                if (!t) return t.err();
                if (out.find_target(t->name)) return rd.fail(t->line, "two targets are called '" + t->name + "'");
                out.targets.push_back(*t);
            }
        } else if (key == "passes") {
            if (!v.is_array() || v.empty()) return rd.fail(at, "'passes' must be a non-empty list of passes");
            for (std::size_t i = 0; i < v.size(); ++i) {
                auto p = read_pass(rd, v[i], at, i);
                if (!p) return p.err();
                if (out.find_pass(p->name)) return rd.fail(p->line, "two passes are called '" + p->name + "'");
                out.passes.push_back(*p);
            }
            has_passes = true;
        } else {
            return rd.fail(at, "unknown key '" + key + "' (known: targets, passes)");
        }
    }
    if (!has_passes) return rd.fail(1, "the configuration has no 'passes'");
    // Targets of a fixed size cost what they declare whether a pass uses them or not: their
    // colour and depth, charged before any backend is asked for them.
    memory_account budget{""};  // its errors name the file and line through rd.fail
    for (const target_config& t : out.targets)
        if (t.width > 0)
            if (status st = budget.charge(target_bytes({.width = t.width, .height = t.height, .color_format = t.format}, {t.width, t.height}).total(),
                                          "target '" + t.name + "' (" + std::to_string(t.width) + "x" + std::to_string(t.height) + ", colour and depth)");
                !st)
                return rd.fail(t.line, st.err().message);
    for (const pass_config& p : out.passes) {
        if (!p.target.empty() && !out.find_target(p.target))
            return rd.fail(p.line, "pass '" + p.name + "' draws into target '" + p.target + "', which is not among 'targets'");
        if (!p.source.empty() && !out.find_target(p.source))
            return rd.fail(p.line, "pass '" + p.name + "' reads target '" + p.source + "', which is not among 'targets'");
    }
    return out;
}

result<renderer_config> load_renderer_config(const std::string& path) {
    auto text = read_file(path, max_config_bytes, "configuration file");
    if (!text) return text.err();
    return parse_renderer_config(*text, path);
}

}  // namespace pace::config
