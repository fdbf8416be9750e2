// pace-hostile-inputs DIR: writes the hostile inputs the budget tests feed Pace (tests/hostile/
// CMakeLists.txt names each with the exit, message and bounds it must meet): files well-formed
// within every declared limit that would cost far more than they say, files whose declared
// numbers wrap, and files that break what the glTF specification says a loader MUST do.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "pace/base/image.hpp"
#include "pace/stream/command_io.hpp"
#include "pace/stream/command_stream.hpp"

namespace {

using nlohmann::json;
namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) {
    std::ofstream f(p, std::ios::binary);
    f << text;
}
void write(const fs::path& p, const std::vector<unsigned char>& bytes) {
    std::ofstream f(p, std::ios::binary);
    f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
}
template <class T>
void put(std::vector<unsigned char>& out, T v) {
    const auto* p = reinterpret_cast<const unsigned char*>(&v);
    out.insert(out.end(), p, p + sizeof v);
}

// One triangle, its buffer beside it: the base of the glTF cases.
json triangle(const std::string& bin) {
    return json{{"asset", {{"version", "2.0"}}},
                {"buffers", json::array({{{"uri", bin}, {"byteLength", 36}}})},
                {"bufferViews", json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}}})},
                {"accessors", json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"}}})},
                {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}}}}})}}})},
                {"nodes", json::array({{{"mesh", 0}}})},
                {"scenes", json::array({{{"nodes", json::array({0})}}})},
                {"scene", 0}};
}
std::vector<unsigned char> triangle_bin(float spread = 1.0f) {
    std::vector<unsigned char> b;
    for (float v : {0.0f, 0.0f, 0.0f, spread, 0.0f, 0.0f, 0.0f, spread, 0.0f}) put(b, v);
    return b;
}
void gltf(const fs::path& dir, const std::string& name, const json& j, const std::vector<unsigned char>& bin) {
    write(dir / (name + ".gltf"), j.dump());
    write(dir / (name + ".bin"), bin);
}

// A skinned triangle on a chain of `joints` joints with `channels` translation channels (one
// sampler) over a clip of `seconds`.
void rig(const fs::path& dir, const std::string& name, int joints, int channels, float seconds) {
    std::vector<unsigned char> b;
    for (float v : {0.0f, 0.0f, 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f, 0.0f}) put(b, v);  // 0: positions
    for (int i = 0; i < 12; ++i) b.push_back(0);                                     // 36: joints (u8)
    for (int v = 0; v < 3; ++v)
        for (float w : {1.0f, 0.0f, 0.0f, 0.0f}) put(b, w);  // 48: weights
    put(b, 0.0f), put(b, seconds);                        // 96: times
    for (int i = 0; i < 6; ++i) put(b, float(i % 3 == 0 ? i : 0));  // 104: translations
    json views = json::array(), accessors = json::array();
    auto view = [&](int offset, int length, int type, const char* kind, int count) {
        views.push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", length}});
        accessors.push_back({{"bufferView", int(views.size()) - 1}, {"componentType", type}, {"count", count}, {"type", kind}});
    };
    view(0, 36, 5126, "VEC3", 3), view(36, 12, 5121, "VEC4", 3), view(48, 48, 5126, "VEC4", 3);
    view(96, 8, 5126, "SCALAR", 2);
    accessors.back()["min"] = {0.0}, accessors.back()["max"] = {seconds};
    view(104, 24, 5126, "VEC3", 2);
    json nodes = json::array({{{"mesh", 0}, {"skin", 0}}});
    json joint_list = json::array();
    for (int j = 0; j < joints; ++j) {
        json n = {{"name", "joint" + std::to_string(j)}};
        if (j + 1 < joints) n["children"] = json::array({j + 2});
        nodes.push_back(n);
        joint_list.push_back(j + 1);
    }
    json chans = json::array();
    for (int c = 0; c < channels; ++c) chans.push_back({{"sampler", 0}, {"target", {{"node", 1 + c % joints}, {"path", "translation"}}}});
    const json j = {{"asset", {{"version", "2.0"}}},
                    {"buffers", json::array({{{"uri", name + ".bin"}, {"byteLength", b.size()}}})},
                    {"bufferViews", views},
                    {"accessors", accessors},
                    {"meshes", json::array({{{"primitives", json::array({{{"attributes", {{"POSITION", 0}, {"JOINTS_0", 1}, {"WEIGHTS_0", 2}}}}})}}})},
                    {"skins", json::array({{{"joints", joint_list}}})},
                    {"animations", json::array({{{"name", "walk"},
                                                 {"samplers", json::array({{{"input", 3}, {"output", 4}, {"interpolation", "LINEAR"}}})},
                                                 {"channels", chans}}})},
                    {"nodes", nodes},
                    {"scenes", json::array({{{"nodes", json::array({0, 1})}}})},
                    {"scene", 0}};
    gltf(dir, name, j, b);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: pace-hostile-inputs DIR\n");
        return 2;
    }
    const fs::path dir = argv[1];
    fs::create_directories(dir);

    {  // an accessor's byteOffset near 2^64: wraps a 64-bit end check
        json j = triangle("wrap.bin");
        j["accessors"][0]["byteOffset"] = 18446744072635809792ull;
        gltf(dir, "wrap", j, triangle_bin());
    }
    {  // a GLB whose BIN chunk claims 8 bytes more than the file holds
        std::string text = triangle("").dump();
        json j = json::parse(text);
        j["buffers"][0].erase("uri");
        text = j.dump();
        while (text.size() % 4) text += ' ';
        const std::vector<unsigned char> bin = triangle_bin();
        std::vector<unsigned char> glb;
        put(glb, 0x46546c67u), put(glb, 2u), put(glb, std::uint32_t(12 + 8 + text.size() + 8 + bin.size()));
        put(glb, std::uint32_t(text.size())), put(glb, 0x4e4f534au);
        glb.insert(glb.end(), text.begin(), text.end());
        put(glb, std::uint32_t(bin.size() + 8)), put(glb, 0x004e4942u);
        glb.insert(glb.end(), bin.begin(), bin.end());
        write(dir / "bin_overread.glb", glb);
        glb[4] = 1;  // version 1, otherwise the same
        write(dir / "version1.glb", glb);
    }
    {  // 40 images naming one 4096x4096 PNG, a material using the last
        pace::image_rgba8 img{4096, 4096, std::vector<std::uint8_t>(std::size_t(4096) * 4096 * 4, 200)};
        (void)pace::write_png(img, dir / "big.png");
        json j = triangle("images.bin");
        j["images"] = json::array();
        for (int i = 0; i < 40; ++i) j["images"].push_back({{"uri", "big.png"}});
        j["textures"] = json::array({{{"source", 39}}});
        j["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
        j["meshes"][0]["primitives"][0]["material"] = 0;
        gltf(dir, "images", j, triangle_bin());
    }
    rig(dir, "palette", 1024, 1, 546.0f);      // 1,024 joints on a 546 s clip: an 800 MB palette
    rig(dir, "channels", 64, 100000, 546.0f);  // 100,000 channels sampled at 16,380 rows
    {  // an extras of 80 MB of empty arrays
        json j = triangle("extras.bin");
        std::string text = j.dump();
        std::string extras = "[";
        extras.reserve(80u << 20);
        while (extras.size() < (80u << 20)) extras += "[],";
        extras += "[]]";
        text.insert(text.size() - 1, ",\"extras\":" + extras);
        write(dir / "extras.gltf", text);
        write(dir / "extras.bin", triangle_bin());
    }
    {  // 60,000 nodes sharing a one-triangle mesh
        json j = triangle("nodes.bin");
        j["nodes"] = json::array();
        j["scenes"][0]["nodes"] = json::array();
        for (int i = 0; i < 60000; ++i) {
            j["nodes"].push_back({{"mesh", 0}, {"translation", {double(i % 250), 0.0, double(i / 250)}}});
            j["scenes"][0]["nodes"].push_back(i);
        }
        gltf(dir, "nodes", j, triangle_bin());
    }
    {  // 63 MB of u8 indices: 21 million degenerate triangles over 256 vertices
        std::vector<unsigned char> b;
        for (int v = 0; v < 256; ++v) put(b, float(v % 16)), put(b, float(v / 16)), put(b, 0.0f);
        const std::size_t n = 63000000;
        b.resize(b.size() + n);
        for (std::size_t i = 0; i < n; ++i) b[256 * 12 + i] = static_cast<unsigned char>((i / 3) % 256);
        json j = triangle("indices.bin");
        j["buffers"][0]["byteLength"] = b.size();
        j["bufferViews"] = json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 256 * 12}},
                                        {{"buffer", 0}, {"byteOffset", 256 * 12}, {"byteLength", n}}});
        j["accessors"] = json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 256}, {"type", "VEC3"}},
                                      {{"bufferView", 1}, {"componentType", 5121}, {"count", n}, {"type", "SCALAR"}}});
        j["meshes"][0]["primitives"][0]["indices"] = 1;
        gltf(dir, "indices", j, b);
    }
    {  // what the specification says a loader MUST refuse
        json j = triangle("draco.bin");
        j["extensionsRequired"] = json::array({"KHR_draco_mesh_compression"});
        j["extensionsUsed"] = json::array({"KHR_draco_mesh_compression"});
        gltf(dir, "draco", j, triangle_bin());
        j = triangle("negative.bin");
        j["accessors"][0]["byteOffset"] = -12;
        gltf(dir, "negative", j, triangle_bin());
        gltf(dir, "flat", triangle("flat.bin"), triangle_bin(0.0f));
        auto textured = [&](const std::string& name, const std::string& uri) {
            json t = triangle(name + ".bin");
            t["images"] = json::array({{{"uri", uri}}});
            t["textures"] = json::array({{{"source", 0}}});
            t["materials"] = json::array({{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}});
            t["meshes"][0]["primitives"][0]["material"] = 0;
            gltf(dir, name, t, triangle_bin());
        };
        textured("devzero", "/dev/zero");
        textured("hugepng", "huge.png");
        textured("nul", "no%00such.png");
        // A PNG header claiming 30000x30000 (nothing follows it).
        std::vector<unsigned char> png = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R',
                                          0, 0, 0x75, 0x30, 0, 0, 0x75, 0x30, 8, 6, 0, 0, 0, 0, 0, 0, 0};
        write(dir / "huge.png", png);
    }
    {  // OBJ: a polygon of 100,000 corners, a concave one (a star) of 200, a BOM, an MTL flood
        // n corners on a circle (inner radius 1: convex) or a star (inner 0.5: concave), their
        // vertices and the face naming them; `faces` copies of the face.
        auto polygon = [](int n, double inner, int faces) {
            std::string obj, face = "f";
            for (int i = 0; i < n; ++i) {
                const double a = 6.283185307179586 * i / n, r = i % 2 ? inner : 1.0;
                obj += "v " + std::to_string(r * std::cos(a)) + " " + std::to_string(r * std::sin(a)) + " 0\n";
                face += " " + std::to_string(i + 1);
            }
            face += "\n";
            obj.reserve(obj.size() + std::size_t(faces) * face.size());
            for (int f = 0; f < faces; ++f) obj += face;
            return obj;
        };
        write(dir / "convex.obj", polygon(100000, 1.0, 1));
        write(dir / "star.obj", polygon(200, 0.5, 1));
        // 10,000 and 30,000 faces naming one concave star of 254 corners: each triangulation about
        // 48,000 steps, the files' 480 million (within the bound) and 1.4 billion (past it).
        write(dir / "stars.obj", polygon(254, 0.5, 10000));
        write(dir / "stars30k.obj", polygon(254, 0.5, 30000));
        write(dir / "bom.obj", "\xEF\xBB\xBFv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
        std::string flood;
        while (flood.size() < (16u << 20) - 16) flood += "newmtl m\n";
        write(dir / "flood.mtl", flood);
        write(dir / "flood.obj", "mtllib flood.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl m\nf 1 2 3\n");
    }
    {  // a configuration with eight unused 16384x16384 targets, and one with a scale of 5e-324
        json targets = json::array();
        for (int i = 0; i < 8; ++i) targets.push_back({{"name", "big" + std::to_string(i)}, {"width", 16384}, {"height", 16384}});
        write(dir / "targets.json", json{{"targets", targets}, {"passes", json::array({{{"type", "world"}}})}}.dump(2));
        write(dir / "scale.json", "{\"targets\": [{\"name\": \"tiny\", \"scale\": 5e-324}],\n \"passes\": [{\"type\": \"world\"}]}\n");
    }
    {  // a command stream of a million empty passes
        pace::command_stream s;
        for (int i = 0; i < 1000000; ++i) {
            s.begin_pass({});
            s.end_pass({});
        }
        (void)pace::save_stream(s, dir / "passes.pace");
    }
    std::printf("pace-hostile-inputs: wrote %s\n", dir.string().c_str());
    return 0;
}
