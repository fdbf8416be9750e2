// pace-character: writes the crowd scene's built-in walker (scenes/src/figure.cpp: the figure
// skinned to 11 joints with its walk and idle clips) as a glTF 2.0 file, so that other tools can
// open the character Pace draws. assets/models/walker.gltf is this tool's output, checked by
// the tests to be what it writes now.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "pace/assets/gltf_export.hpp"
#include "pace/scenes/figure.hpp"

int main(int argc, char** argv) {
    if (argc != 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0) {
        std::fprintf(argc == 2 ? stdout : stderr,
                     "usage: pace-character OUT.gltf|OUT.glb\n\n"
                     "Writes the crowd scene's walker (a skinned figure with walk and idle clips) as glTF 2.0.\n");
        return argc == 2 ? 0 : 2;
    }
    const std::string out = argv[1];
    const bool binary = out.size() > 4 && out.compare(out.size() - 4, 4, ".glb") == 0;
    if (!binary && !(out.size() > 5 && out.compare(out.size() - 5, 5, ".gltf") == 0)) {
        std::fprintf(stderr, "pace-character: '%s': the output is a .gltf or .glb file\n", out.c_str());
        return 2;
    }
    auto bytes = pace::export_gltf(pace::pacemark::make_walker(), binary);
    if (!bytes) {
        std::fprintf(stderr, "pace-character: %s\n", bytes.err().message.c_str());
        return 1;
    }
    std::ofstream file(out, std::ios::binary);
    file.write(reinterpret_cast<const char*>(bytes->data()), std::streamsize(bytes->size()));
    file.close();
    if (!file) {
        std::fprintf(stderr, "pace-character: cannot write '%s'\n", out.c_str());
        return 1;
    }
    std::printf("pace-character: wrote %s (%zu bytes)\n", out.c_str(), bytes->size());
    return 0;
}
