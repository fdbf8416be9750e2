// custom_shader: a program of the application's own, with parameters of its own, drawn on gl
// and vk. Pace compiles its GLSL at run time, checks what it reads against what the program
// declares and what the pipeline feeds it, and draws it like its own.
//   custom_shader [OUT_DIR]   writes OUT_DIR/custom_shader-gl.png and -vk.png
#include <string>

#include "example_crowd.hpp"

namespace {

const char* vertex = R"(#version 450
#include "pace.glsl"
layout(location = PACE_POSITION) in vec3 position;
layout(location = PACE_NORMAL) in vec3 normal;
PACE_INSTANCE_TRANSFORM_INPUTS
layout(location = 0) out vec3 v_world;
layout(location = 1) out vec3 v_normal;
void main() {
    v_world = PACE_INSTANCE_POINT(vec4(position, 1.0));
    v_normal = PACE_INSTANCE_NORMAL(normal);
    gl_Position = pass.view_projection * vec4(v_world, 1.0);
}
)";

// Stripes across the world, two colours and a width: the application's parameter block.
const char* fragment = R"(#version 450
#include "pace.glsl"
PACE_UBO(1, 0, 1) uniform stripes_block {
    vec4 color_a;
    vec4 color_b;
    vec4 width;  // x: a stripe's width in world units
} stripes;
layout(location = 0) in vec3 v_world;
layout(location = 1) in vec3 v_normal;
layout(location = 0) out vec4 frag_color;
void main() {
    const bool a = mod(floor((v_world.x + v_world.z) / stripes.width.x), 2.0) == 0.0;
    const float light = 0.4 + 0.6 * max(dot(normalize(v_normal), normalize(vec3(0.4, 0.8, 0.45))), 0.0);
    frag_color = vec4((a ? stripes.color_a : stripes.color_b).rgb * light, 1.0);
}
)";

struct stripes_constants {
    glm::vec4 color_a{0.95f, 0.75f, 0.2f, 1.0f};
    glm::vec4 color_b{0.15f, 0.3f, 0.6f, 1.0f};
    glm::vec4 width{0.12f, 0, 0, 0};
};

}  // namespace

int main(int argc, char** argv) {
    const std::string out = argc > 1 ? argv[1] : ".";
    for (const char* name : {"gl", "vk"}) {
        auto made = pace::make_backend(name, {.width = 480, .height = 270});
        if (!made) return std::fprintf(stderr, "custom_shader: %s: %s\n", name, made.err().message.c_str()), 1;
        pace::backend& b = **made;
        // What the program reads is declared here and checked against its shaders' reflection.
        if (pace::status s = b.create_program({.name = "stripes", .vertex_source = vertex, .fragment_source = fragment,
                                               .constants_size = sizeof(stripes_constants), .textures = 0});
            !s)
            return std::fprintf(stderr, "custom_shader: %s: %s\n", name, s.err().message.c_str()), 1;
        const pace::mesh_data box = example::box();
        auto pipeline = b.create_pipeline({.name = "stripes", .program = "stripes", .format = pace::interleaved_format(box),
                                           .instance_inputs = pace::instance_input::transform});
        pace::parameter_block_desc pd{.name = "stripes"};
        pd.set_constants(stripes_constants{});
        auto params = b.create_parameter_block(pd);
        if (!pipeline || !params)
            return std::fprintf(stderr, "custom_shader: %s: %s\n", name, (!pipeline ? pipeline.err() : params.err()).message.c_str()), 1;

        pace::scene_database db(b);
        auto material = db.add_material({.name = "stripes", .passes = {{*pipeline, *params}}});
        auto mesh = material ? db.add_mesh(box, std::span(&*material, 1)) : pace::result<pace::mesh_handle>(material.err());
        if (!mesh) return std::fprintf(stderr, "custom_shader: %s: %s\n", name, mesh.err().message.c_str()), 1;
        pace::renderer r(b, db);
        auto& world = static_cast<pace::default_pass&>(r.add_pass(std::make_unique<pace::default_pass>("world")));
        world.clear_color = {0.9f, 0.9f, 0.92f, 1.0f};
        world.camera.look_at({1.6f, 1.4f, 2.4f}, {0, 0.3f, 0});
        world.camera.set_perspective(glm::radians(50.0f), 480.0f / 270.0f, 0.1f, 20.0f);
        for (int i = -2; i <= 2; ++i)
            r.submit(pace::instance(*mesh, glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(0.6f * float(i), 0, -0.3f * float(i * i))),
                                                      0.4f * float(i), glm::vec3(0, 1, 0))));
        if (pace::status s = r.render(); !s) return std::fprintf(stderr, "custom_shader: %s: %s\n", name, s.err().message.c_str()), 1;
        auto image = b.read_pixels({});
        const std::string path = out + "/custom_shader-" + name + ".png";
        if (!image || !pace::write_png(*image, path))
            return std::fprintf(stderr, "custom_shader: %s: cannot write %s\n", name, path.c_str()), 1;
        std::printf("custom_shader: %s drew %u boxes with the application's program: %s\n", name, r.stats().visible_instances,
                    path.c_str());
    }
    return 0;
}
