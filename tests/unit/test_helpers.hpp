// Shared set-up for the unit tests: a null backend with a flat pipeline, materials and a quad.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include "pace/frame/camera.hpp"
#include "pace/frame/instance.hpp"
#include "pace/device/null_backend.hpp"
#include "pace/frame/renderer.hpp"
#include "pace/frame/scene_database.hpp"

namespace pace::test {

// A fresh folder for one test, named after it, removed afterwards; write() puts a file in it.
struct temp_dir {
    std::filesystem::path path = std::filesystem::temp_directory_path() /
                                 ("pace_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    temp_dir() { std::filesystem::create_directories(path); }
    ~temp_dir() { std::filesystem::remove_all(path); }
    std::filesystem::path write(const std::string& name, const std::string& text) const {
        std::filesystem::create_directories((path / name).parent_path());
        std::ofstream(path / name, std::ios::binary) << text;
        return path / name;
    }
};

// Collects log messages while alive, so tests can assert on codes.
struct log_capture {
    struct entry {
        log_level level;
        log_code code;
        std::string message;
    };
    std::vector<entry> entries;
    log_capture() {
        set_logger([this](log_level l, log_code c, std::string_view m) { entries.push_back({l, c, std::string(m)}); });
    }
    ~log_capture() { set_logger({}); }
    bool saw(log_code c) const {
        for (const entry& e : entries)
            if (e.code == c) return true;
        return false;
    }
};

struct world {
    std::unique_ptr<backend> b = make_null_backend({.width = 64, .height = 64});
    scene_database db{*b};
    pipeline_handle pipeline = *b->create_pipeline({.name = "flat", .program = "flat_color",
                                                    .format = vertex_format::interleaved(
                                                        {{vertex_semantic::position, vertex_type::float3}})});

    material_handle make_material(const char* name, bool translucent = false, int passes = 1) {
        parameter_block_desc pd{.name = name};
        pd.set_constants(glm::vec4(1.0f));
        material_desc md{.name = name, .translucent = translucent};
        for (int i = 0; i < passes; ++i) md.passes.push_back({pipeline, *b->create_parameter_block(pd)});
        return *db.add_material(md);
    }

    // A unit quad in the XY plane with `submeshes` submeshes (two triangles each, same vertices).
    mesh_handle make_mesh(std::vector<material_handle> materials) {
        mesh_data m{.name = "quad"};
        m.positions = {{-0.5f, -0.5f, 0}, {0.5f, -0.5f, 0}, {0.5f, 0.5f, 0}, {-0.5f, 0.5f, 0}};
        for (std::size_t i = 0; i < materials.size(); ++i) {
            m.submeshes.push_back({static_cast<std::uint32_t>(m.indices.size()), 6, static_cast<std::uint32_t>(i)});
            m.indices.insert(m.indices.end(), {0, 1, 2, 0, 2, 3});
        }
        return *db.add_mesh(m, materials);
    }
};

// A camera at the origin looking down -Z, 90 degrees, square.
inline camera forward_camera(float far_plane = 100.0f) {
    camera c;
    c.look_at({0, 0, 0}, {0, 0, -1});
    c.set_perspective(glm::radians(90.0f), 1.0f, 0.1f, far_plane);
    return c;
}

inline glm::mat4 at(float x, float y, float z) { return glm::translate(glm::mat4(1.0f), {x, y, z}); }

}  // namespace pace::test
