#include "pace/config/renderer_config.hpp"

#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "pace/config/json_lines.hpp"
#include "pace/commands.hpp"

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
            if (!v[i].is_number() || v[i].get<double>() < 0.0 || v[i].get<double>() > 1.0)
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
    if (s == "sky_box") return pass_type::sky_box;
    if (s == "world") return pass_type::world;
    if (s == "hud") return pass_type::hud;
    if (s == "clear") return pass_type::clear;
    if (s == "debug_bounds") return pass_type::debug_bounds;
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
            if (!v.is_number() || v.get<double>() <= 0.0 || v.get<double>() > 4.0)
                return rd.fail(at, where + ": 'scale' must be a number above 0 and at most 4, got " + v.dump());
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
    int color_line = 0, clear_line = 0, clear_color_line = 0;
    for (const auto& [key, v] : p.items()) {
        const int at = rd.next_key_line();
        if (key == "type") {
            auto t = v.is_string() ? type_of(v.get<std::string>()) : result<pass_type>(make_error(log_code::invalid_argument, ""));
            if (!t)
                return rd.fail(at, where + ": unknown pass type " + v.dump() + " (known: sky_box, world, hud, clear, debug_bounds)");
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
        } else {
            return rd.fail(at, where + ": unknown key '" + key +
                                   "' (known: type, name, enabled, target, clear, clear_color, zenith, horizon, ground, color)");
        }
    }
    if (!typed) return rd.fail(line, where + " has no 'type' (sky_box, world, hud, clear or debug_bounds)");
    if (out.type != pass_type::sky_box && !sky_keys.empty())
        return rd.fail(sky_keys.front().second, where + ": '" + sky_keys.front().first + "' is a sky_box option, not " +
                                                     std::string(to_string(out.type)) + "'s");
    // Passes that draw over the frame clear nothing; only world and clear passes take a colour.
    const bool draws_over = out.type == pass_type::hud || out.type == pass_type::debug_bounds;
    if (draws_over && clear_line)
        return rd.fail(clear_line, where + ": 'clear' is not a " + std::string(to_string(out.type)) +
                                       " option: it draws over what earlier passes drew");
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
        case pass_type::sky_box: return "sky_box";
        case pass_type::world: return "world";
        case pass_type::hud: return "hud";
        case pass_type::clear: return "clear";
        case pass_type::debug_bounds: return "debug_bounds";
    }
    return "unknown";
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
    json doc;
    try {
        doc = json::parse(text.begin(), text.end());
    } catch (const json::parse_error& e) {
        return make_error(log_code::parse_error, std::string(source) + ":" + std::to_string(line_of(text, e.byte > 0 ? e.byte - 1 : 0)) +
                                                     ": malformed JSON: " + e.what());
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
    for (const pass_config& p : out.passes)
        if (!p.target.empty() && !out.find_target(p.target))
            return rd.fail(p.line, "pass '" + p.name + "' draws into target '" + p.target + "', which is not among 'targets'");
    return out;
}

result<renderer_config> load_renderer_config(const std::string& path) {
    std::ifstream f(path, std::ios::binary);
    if (!f) return make_error(log_code::io_error, path + ": cannot open the configuration file");
    std::stringstream ss;
    ss << f.rdbuf();
    return parse_renderer_config(ss.str(), path);
}

}  // namespace pace::config
