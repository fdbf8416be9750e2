// The renderer configuration file: what it reads, and that every mistake names its line.
#include <gtest/gtest.h>

#include "pace/config/json_lines.hpp"
#include "pace/stream/commands.hpp"
#include "pace/config/renderer_config.hpp"
#include "pace/frame/material.hpp"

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
              "horizon, ground, color, contexts, size, direction, source, exposure, glow_strength, glow_threshold, "
              "glow_step)");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"bloom\" } ] }"),
              "c.json:1: pass 1: unknown pass type \"bloom\" (known: sky_box, world, hud, clear, debug_bounds, shadow_map, post)");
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

TEST(renderer_config, reads_shadow_map_post_and_contexts) {
    const char* text = R"({
  "targets": [ { "name": "scene" } ],
  "passes": [
    { "type": "shadow_map", "size": 1024, "direction": [0, -1, -1], "contexts": ["shadow", "world"] },
    { "type": "world", "target": "scene", "contexts": ["world"] },
    { "type": "post", "source": "scene", "exposure": 2, "glow_step": 3 }
  ]
})";
    auto c = parse_renderer_config(text, "c.json");
    ASSERT_TRUE(c.ok()) << c.err().message;
    ASSERT_EQ(c->passes.size(), 3u);
    EXPECT_EQ(c->passes[0].type, pass_type::shadow_map);
    EXPECT_EQ(*c->passes[0].size, 1024u);
    EXPECT_EQ(*c->passes[0].direction, glm::vec3(0, -1, -1));
    EXPECT_EQ(*c->passes[0].contexts, material_context::bit(material_context::shadow) | material_context::bit(material_context::world));
    EXPECT_EQ(*c->passes[1].contexts, material_context::bit(material_context::world));
    EXPECT_EQ(c->passes[2].source, "scene");
    EXPECT_FLOAT_EQ(*c->passes[2].exposure, 2.0f);
    EXPECT_FLOAT_EQ(*c->passes[2].glow_step, 3.0f);
    EXPECT_FALSE(c->passes[2].glow_strength.has_value());
}

TEST(renderer_config, shadow_map_and_post_mistakes_name_their_line) {
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"world\",\n \"size\": 512 } ] }"),
              "c.json:2: pass 1: 'size' is a shadow_map option, not world's");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"hud\", \"contexts\": [\"world\"] } ] }"),
              "c.json:1: pass 1: 'contexts' is a world or shadow_map option, not hud's");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"world\", \"contexts\": [\"glow\"] } ] }"),
              "c.json:1: pass 1: 'contexts' holds \"glow\"; the material contexts are \"world\" and \"shadow\"");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"shadow_map\", \"size\": 8 } ] }"),
              "c.json:1: pass 1: 'size' must be a whole number of texels from 16 to 8192, got 8");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"shadow_map\", \"target\": \"x\" } ] }"),
              "c.json:1: pass 1: a shadow_map draws into its own depth-only target; it takes no 'target'");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"post\" } ] }"),
              "c.json:1: pass 1: a post pass needs a 'source', the target it reads");
    EXPECT_EQ(error_of("{ \"passes\": [\n { \"type\": \"post\", \"source\": \"scene\" } ] }"),
              "c.json:1: pass 'post' reads target 'scene', which is not among 'targets'");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"post\", \"source\": \"s\", \"exposure\": 0 } ] }"),
              "c.json:1: pass 1: 'exposure' must be a number from 0.01 to 16.0, got 0");
    EXPECT_EQ(error_of("{ \"passes\": [ { \"type\": \"post\", \"source\": \"s\", \"target\": \"s\" } ] }"),
              "c.json:1: pass 1: a post pass cannot read the target it draws into ('s')");
}

TEST(renderer_config, malformed_json_names_the_line) {
    const std::string e = error_of("{\n  \"passes\": [\n    { \"type\": \"world\" },\n    { \"type\": }\n  ]\n}");
    EXPECT_EQ(e.rfind("c.json:4: malformed JSON:", 0), 0u) << e;
    EXPECT_EQ(load_renderer_config("/no/such/config.json").err().message,
              "/no/such/config.json: cannot open the configuration file: no such file");
}

TEST(renderer_config, key_lines_follow_the_text) {
    // Strings holding quotes, colons and newlines are not keys; keys on later lines are counted.
    EXPECT_EQ(key_lines("{\"a\": \"x:\\\"y\\\"\",\n \"b\"\n : [ {\"c\": 1} ],\n\"d\": \"e\"}"), (std::vector<int>{1, 2, 3, 4}));
    EXPECT_EQ(line_of("a\nb\nc", 4), 3);
}

}  // namespace
}  // namespace pace::config
