# libpace_assets: importers (Wavefront OBJ + MTL through tinyobjloader, every line checked and
# every path kept beside the file); glTF and LOD baking come here next.
add_library(pace_assets src/obj_import.cpp src/lod_generate.cpp src/mesh_normals.cpp)
add_library(pace::assets ALIAS pace_assets)
target_include_directories(pace_assets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(pace_assets PUBLIC pace_core PRIVATE tinyobjloader::tinyobjloader meshoptimizer::meshoptimizer)
