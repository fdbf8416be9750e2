// The renderer configuration file: what it reads, and that every mistake names its line.
#include <gtest/gtest.h>

#include "pace/config/json_lines.hpp"
#include "pace/commands.hpp"
#include "pace/config/renderer_config.hpp"

namespace pace::config {
namespace {

std::string error_of(std::string_view text) {
    auto c = parse_renderer_config(text, "c.json");
    EXPECT_FALSE(c.ok()) << text;
    return c ? std::string() : c.err().message;
}

TEST(renderer_config, reads_targets_and_passes_in_order) {
    const char* text = R"({
  "targets": [ { "name": "scene", "scale": 0.5, "format": "srgb8_alpha8" },
               { "name": "shadow", "width": 1024, "height": 1024 } ],
  "passes": [
    { "type": "sky_box", "zenith": [0.1, 0.2, 0.9], "ground": [0.3, 0.3, 0.3, 1] },
    { "type": "world", "clear": ["depth"], "target": "scene" },
    { "type": "clear", "name": "between", "clear": ["color", "depth"], "clear_color": [0, 0, 0, 1] },
    { "type": "hud", "enabled": false }
  ]
})";
    auto c = parse_renderer_config(text, "c.json");
    ASSERT_TRUE(c.ok()) << c.err().message;
    ASSERT_EQ(c->targets.size(), 2u);
    EXPECT_EQ(c->targets[0].name, "scene");
    EXPECT_FLOAT_EQ(c->targets[0].scale, 0.5f);
    EXPECT_EQ(c->targets[0].format, texture_format::srgb8_alpha8);
    EXPECT_EQ(c->targets[1].width, 1024u);
    ASSERT_EQ(c->passes.size(), 4u);
    EXPECT_EQ(c->passes[0].type, pass_type::sky_box);
    EXPECT_EQ(c->passes[0].name, "sky_box");  // the type's name by default
    EXPECT_EQ(*c->passes[0].zenith, glm::vec4(0.1f, 0.2f, 0.9f, 1.0f));
    EXPECT_FALSE(c->passes[0].horizon.has_value());
    EXPECT_EQ(*c->passes[1].clear_flags, clear_depth_bit);
    EXPECT_EQ(c->passes[1].target, "scene");
    EXPECT_EQ(c->passes[2].name, "between");
    EXPECT_EQ(*c->passes[2].clear_flags, clear_color_bit | clear_depth_bit);
    EXPECT_FALSE(c->passes[3].enabled);
    EXPECT_EQ(c->passes[3].line, 4);  // the line of its list's key
}

TEST(renderer_config, every_mistake_names_its_line_and_what_is_wrong) {
    EXPECT_EQ(error_of("{\n  \"passes\": [\n    { \"type\": \"world\",\n      \"colour\": 1 }\n  ]\n}"),
              "c.json:4: pass 1: unknown key 'colour' (known: type, name, enabled, target, clear, clear_color, zenith, "
              "horizon, ground, color)");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"bloom\" } ] }"),
              "c.json:1: pass 1: unknown pass type \"bloom\" (known: sky_box, world, hud, clear, debug_bounds)");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"hud\", \"color\": [1, 0, 0] } ] }"),
              "c.json:1: pass 1: 'color' is a debug_bounds option, not hud's");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"hud\",\n \"clear\": [\"color\"] } ] }"),
              "c.json:2: pass 1: 'clear' is not a hud option: it draws over what earlier passes drew");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"sky_box\", \"clear_color\": [0, 0, 0] } ] }"),
              "c.json:1: pass 1: 'clear_color' is not a sky_box option");
    EXPECT_EQ(error_of("{\n\"passes\": [ {\"type\": \"world\", \"target\": \"nowhere\"} ]\n}"),
              "c.json:2: pass 'world' draws into target 'nowhere', which is not among 'targets'");
    EXPECT_EQ(error_of("{\n\"passes\": [ {\"type\": \"hud\"},\n {\"type\": \"hud\"} ]}"), "c.json:2: two passes are called 'hud'");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"world\", \"enabled\": \"yes\" } ] }"),
              "c.json:1: pass 1: 'enabled' must be true or false, got \"yes\"");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"world\",\n \"zenith\": [1, 1, 1] } ] }"),
              "c.json:2: pass 1: 'zenith' is a sky_box option, not world's");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"sky_box\", \"ground\": [2, 0, 0] } ] }"),
              "c.json:1: pass 1: 'ground' must hold numbers from 0 to 1, got [2,0,0]");
    EXPECT_EQ(error_of("{ \"targets\": [ { \"name\": \"a\", \"width\": 64 } ], \"passes\": [ {\"type\": \"hud\"} ] }"),
              "c.json:1: target 1 'a' needs both 'width' and 'height', or neither");
    EXPECT_EQ(error_of("{ \"pases\": [] }"), "c.json:1: unknown key 'pases' (known: targets, passes)");
    EXPECT_EQ(error_of("{ \"targets\": [] }"), "c.json:1: the configuration has no 'passes'");
    EXPECT_EQ(error_of("[1, 2]"), "c.json:1: the configuration must be a JSON object, got array");
}

TEST(renderer_config, malformed_json_names_the_line) {
    const std::string e = error_of("{\n  \"passes\": [\n    { \"type\": \"world\" },\n    { \"type\": }\n  ]\n}");
    EXPECT_EQ(e.rfind("c.json:4: malformed JSON:", 0), 0u) << e;
    EXPECT_EQ(load_renderer_config("/no/such/config.json").err().message,
              "/no/such/config.json: cannot open the configuration file");
}

TEST(renderer_config, key_lines_follow_the_text) {
    // Strings holding quotes, colons and newlines are not keys; keys on later lines are counted.
    EXPECT_EQ(key_lines("{\"a\": \"x:\\\"y\\\"\",\n \"b\"\n : [ {\"c\": 1} ],\n\"d\": \"e\"}"), (std::vector<int>{1, 2, 3, 4}));
    EXPECT_EQ(line_of("a\nb\nc", 4), 3);
}

}  // namespace
}  // namespace pace::config
