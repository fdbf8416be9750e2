// EXT_meshopt_compression (gltfpack -cc, glTF-Transform's meshopt): buffer views whose bytes
// are a meshoptimizer stream in another buffer. The buffer such a view names is a fallback that a
// file which requires the extension leaves without data; tinygltf 2.7 refuses a buffer whose
// declared length its file does not hold, so before it loads, each fallback buffer without data
// becomes four bytes of zeros (the JSON rewritten, and a .glb put back together around it).
// After it loads, each compressed view is decoded with meshoptimizer (vertex, index or index-sequence
// codec, then the octahedral, quaternion or exponential filter) into a buffer of its own, and
// the view points there: the importer reads it as any other.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "pace/base/budget.hpp"
#include "pace/base/result.hpp"

namespace tinygltf {
class Model;
}

namespace pace {

// The file's bytes with every fallback buffer that has no data of its own replaced, or
// nothing when the file has none (most files: only files naming EXT_meshopt_compression are
// parsed). `json` is the file's JSON (all of a .gltf, a .glb's first chunk); the copy is charged.
result<std::optional<std::vector<unsigned char>>> meshopt_prepare(std::span<const std::byte> file, bool binary,
                                                                 std::string_view json, memory_account& budget,
                                                                 const std::string& name);

// Decodes the model's compressed views in place; errors name the view.
status meshopt_decode(tinygltf::Model& model, memory_account& budget, const std::string& name);

}  // namespace pace
