# libpace_assets: importers (Wavefront OBJ + MTL through tinyobjloader, every line checked and
# every path kept beside the file) and bakers: LOD levels (meshoptimizer) and impostor atlases
# (drawn with Pace's own renderer and passes).
add_library(pace_assets src/animation_bake.cpp src/impostor_bake.cpp src/lod_generate.cpp src/mesh_normals.cpp src/mesh_tangents.cpp src/metallic_roughness.cpp
                        src/gltf_export.cpp src/gltf_import.cpp src/gltf_meshopt.cpp src/gltf_prescan.cpp src/polygon_triangulate.cpp src/obj_import.cpp src/skeleton.cpp)
add_library(pace::assets ALIAS pace_assets)
pace_public_headers(pace_assets ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_assets PUBLIC pace_frame PRIVATE pace_passes tinyobjloader::tinyobjloader meshoptimizer::meshoptimizer TinyGLTF::TinyGLTF
                                          nlohmann_json::nlohmann_json)
