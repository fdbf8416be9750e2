// hello: one mesh, drawn on every backend Pace has here, one PNG each.
//   hello [OUT_DIR]   writes OUT_DIR/hello-gl.png and OUT_DIR/hello-vk.png (null draws nothing)
#include <cstdio>
#include <string>

#include <pace/pace.hpp>

int main(int argc, char** argv) {
    const std::string out = argc > 1 ? argv[1] : ".";
    for (const char* name : {"null", "gl", "vk"}) {
        auto backend = pace::make_backend(name, {.width = 320, .height = 240});
        if (!backend) {
            std::fprintf(stderr, "hello: %s: %s\n", name, backend.err().message.c_str());
            return 1;
        }
        pace::backend& b = **backend;
        // A triangle, counter-clockwise seen from the camera, with one material.
        pace::mesh_data tri{.name = "triangle"};
        tri.positions = {{-1, -1, 0}, {1, -1, 0}, {0, 1, 0}};
        tri.indices = {0, 1, 2};
        tri.submeshes = {{0, 3, 0}};
        auto pipeline = b.create_pipeline({.name = "hello", .program = "flat_color", .format = pace::interleaved_format(tri)});
        pace::parameter_block_desc colour{.name = "hello.orange"};
        colour.set_constants(glm::vec4(1.0f, 0.55f, 0.1f, 1.0f));
        auto params = b.create_parameter_block(colour);
        if (!pipeline || !params) return std::fprintf(stderr, "hello: %s: no pipeline or parameters\n", name), 1;

        pace::scene_database db(b);
        auto material = db.add_material({.name = "orange", .passes = {{*pipeline, *params}}});
        auto mesh = material ? db.add_mesh(tri, std::span(&*material, 1)) : pace::result<pace::mesh_handle>(material.err());
        if (!mesh) return std::fprintf(stderr, "hello: %s: %s\n", name, mesh.err().message.c_str()), 1;

        pace::renderer r(b, db, 320, 240);
        auto pass = std::make_unique<pace::default_pass>("world");
        pass->clear_color = {0.1f, 0.1f, 0.15f, 1.0f};
        pass->camera.look_at({0, 0, 3}, {0, 0, 0});
        pass->camera.set_perspective(glm::radians(60.0f), 320.0f / 240.0f, 0.1f, 10.0f);
        r.add_pass(std::move(pass));
        r.submit(pace::instance(*mesh, glm::mat4(1.0f)));
        if (pace::status st = r.render(); !st) return std::fprintf(stderr, "hello: %s: %s\n", name, st.err().message.c_str()), 1;
        (void)b.finish();

        std::printf("hello: %s drew %u instance(s) in %u draw(s)\n", name, r.stats().visible_instances, r.stats().draws);
        if (std::string(name) == "null") continue;  // it draws nothing to read back
        auto image = b.read_pixels({});
        const std::string path = out + "/hello-" + name + ".png";
        if (!image || !pace::write_png(*image, path)) return std::fprintf(stderr, "hello: %s: cannot write %s\n", name, path.c_str()), 1;
        std::printf("hello: wrote %s\n", path.c_str());
    }
    return 0;
}
