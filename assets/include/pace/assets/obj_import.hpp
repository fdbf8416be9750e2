/// \file
/// Wavefront OBJ (+ MTL) import into CPU-side mesh_data through tinyobjloader: positions,
/// normals and uvs, vertices de-duplicated, one submesh per material. Errors name the file and
/// the line.
#pragma once

#include <filesystem>
#include <string_view>

#include "pace/frame/mesh.hpp"
#include "pace/base/result.hpp"

namespace pace {

/// The most materials an OBJ's MTL files may define, and its faces use: each used one is a
/// submesh, and a renderable's submeshes are grouped in time that grows with their square.
inline constexpr std::size_t max_obj_materials = 1024;
/// The most corners an OBJ face may have (a polygon of more is refused, naming its line).
inline constexpr std::size_t max_face_corners = 255;

/// Reads a Wavefront OBJ file and the MTL files it names beside it; errors name the file and line.
result<mesh_data> import_obj(const std::filesystem::path& path);
/// `name` stands for the file in messages; MTL text may be empty.
result<mesh_data> import_obj_text(std::string_view obj_text, std::string_view mtl_text,
                                  std::string_view name = "<memory>");

}  // namespace pace
