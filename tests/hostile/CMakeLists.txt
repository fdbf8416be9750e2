# The hostile inputs (label hostile): each well-formed within its declared limits but costing far
# more than it says, or wrapping a declared number, or breaking what the glTF specification says
# a loader MUST do. Each must end with its exit and message within 20 s, its peak resident
# memory (polled) under 1.5 GB, and by no signal: docs/testing.md lists them with their budgets.
add_executable(pace-hostile-inputs ${CMAKE_CURRENT_SOURCE_DIR}/make_inputs.cpp)
target_link_libraries(pace-hostile-inputs PRIVATE pace_stream pace_base nlohmann_json::nlohmann_json)
# GCC 12 takes std::string concatenation for an overlapping memcpy (a known false positive).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(pace-hostile-inputs PRIVATE -Wno-restrict)
endif()

set(HOSTILE ${CMAKE_CURRENT_BINARY_DIR}/hostile)
set(PROBE ${CMAKE_CURRENT_SOURCE_DIR}/probe.sh)
add_test(NAME hostile.setup COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/setup.sh $<TARGET_FILE:pace-hostile-inputs>
                                    $<TARGET_FILE:pacemark> ${HOSTILE})
set_tests_properties(hostile.setup PROPERTIES LABELS hostile FIXTURES_SETUP hostile_inputs TIMEOUT 120)

# hostile_case(NAME CODE PATTERN COMMAND...): the input's exit and message, within 20 s and 1.5 GB.
function(hostile_case name code pattern)
  add_test(NAME hostile.${name} COMMAND ${PROBE} ${code} "${pattern}" 1500 20 ${ARGN})
  set_tests_properties(hostile.${name} PROPERTIES LABELS hostile FIXTURES_REQUIRED hostile_inputs TIMEOUT 60)
endfunction()
set(MESH $<TARGET_FILE:pacemark> --backend null --frames 1 --warmup 0 --size 64x48 --quiet --mesh)
set(AGENT $<TARGET_FILE:pacemark> --backend null --frames 1 --warmup 0 --size 64x48 --quiet --scene crowd --instances 10 --mesh)
set(REPLAY $<TARGET_FILE:pace-replay>)

hostile_case(gltf.offset_wraps 1 "run past buffer view" ${MESH} ${HOSTILE}/wrap.gltf)
hostile_case(glb.bin_chunk_past_the_file 1 "the GLB's BIN chunk says 44 bytes; 36 follow its header" ${MESH} ${HOSTILE}/bin_overread.glb)
hostile_case(glb.version_1 1 "GLB version 1 (Pace reads glTF 2.0, GLB version 2)" ${MESH} ${HOSTILE}/version1.glb)
hostile_case(gltf.forty_images_of_one_png 0 "" ${MESH} ${HOSTILE}/images.gltf)
hostile_case(gltf.palette_of_1024_joints 1 "a palette of 3072x16381 RGBA32F texels, and its upload's copy, would take 1.5 GiB" ${AGENT} ${HOSTILE}/palette.gltf)
hostile_case(gltf.channels_on_a_long_clip 1 "samples (at most 67108864)" ${AGENT} ${HOSTILE}/channels.gltf)
hostile_case(gltf.extras_of_empty_arrays 1 "values) parsed would take" ${MESH} ${HOSTILE}/extras.gltf)
hostile_case(gltf.sixty_thousand_nodes 0 "" ${MESH} ${HOSTILE}/nodes.gltf)
hostile_case(gltf.degenerate_u8_triangles 1 "" ${MESH} ${HOSTILE}/indices.gltf)
hostile_case(gltf.draco_required 1 "requires the extension KHR_draco_mesh_compression, which Pace does not read" ${MESH} ${HOSTILE}/draco.gltf)
hostile_case(gltf.negative_offset 1 "\"byteOffset\": -12 is negative" ${MESH} ${HOSTILE}/negative.gltf)
hostile_case(gltf.no_extent 1 "no extent: every vertex is at (0.000000, 0.000000, 0.000000)" ${MESH} ${HOSTILE}/flat.gltf)
hostile_case(gltf.image_of_dev_zero 1 "image 0 was not decoded (" ${MESH} ${HOSTILE}/devzero.gltf)
hostile_case(gltf.png_of_30000_squared 1 "30000x30000 is over the limit" ${MESH} ${HOSTILE}/hugepng.gltf)
hostile_case(gltf.nul_in_a_uri 1 "\\x00" ${MESH} ${HOSTILE}/nul.gltf)
hostile_case(obj.polygon_of_100000_corners 1 "convex.obj:100001: a face of 100000 corners (at most 255)" ${MESH} ${HOSTILE}/convex.obj)
hostile_case(obj.concave_polygon_of_200 0 "" ${MESH} ${HOSTILE}/star.obj)
hostile_case(obj.ten_thousand_concave_polygons 0 "" ${MESH} ${HOSTILE}/stars.obj)
# Past the memory budget at the default (1.1 GB parsed); with room, past the triangulation's steps.
hostile_case(obj.thirty_thousand_concave_polygons 1 "takes the file's concave polygons past 536870912 triangulation steps"
             $<TARGET_FILE:pacemark> --memory-budget 2G --backend null --frames 1 --warmup 0 --size 64x48 --quiet --mesh ${HOSTILE}/stars30k.obj)
hostile_case(obj.byte_order_mark 0 "" ${MESH} ${HOSTILE}/bom.obj)
hostile_case(mtl.newmtl_flood 1 "more than 1024 materials" ${MESH} ${HOSTILE}/flood.obj)
hostile_case(config.unused_huge_targets 1 "target 'big0' (16384x16384, colour and depth) would take 2.0 GiB"
             $<TARGET_FILE:pacemark> --backend null --frames 1 --warmup 0 --quiet --scene showcase --config ${HOSTILE}/targets.json)
hostile_case(config.scale_of_5e-324 1 "scale.json:1: target 1: 'scale' must be a number from 1/64"
             $<TARGET_FILE:pacemark> --backend null --frames 1 --warmup 0 --quiet --scene showcase --config ${HOSTILE}/scale.json)
hostile_case(capture.frame_of_16384_squared 1 "its frame (16384x16384) would take 2.0 GiB" ${REPLAY} ${HOSTILE}/capture_big --backend null)
hostile_case(capture.texture_of_16384_squared_rgba32f_on_vk 1 "resource 0 (texture) would take 4.0 GiB" ${REPLAY} ${HOSTILE}/capture_texture --backend vk)
hostile_case(capture.a_million_passes 1 "1000000 passes in the frame; the most is 4096" ${REPLAY} ${HOSTILE}/capture_passes --backend null)
hostile_case(capture.index_and_vertex_swapped 1 "is an index buffer" ${REPLAY} ${HOSTILE}/capture_swapped --backend null)
hostile_case(capture.attribute_past_its_stride 1 "runs past its stream's stride of 12" ${REPLAY} ${HOSTILE}/capture_stride --backend null)
hostile_case(replay.out_on_null 2 "the null backend draws nothing" ${REPLAY} ${HOSTILE}/capture --backend null --out ${HOSTILE}/null.png)
hostile_case(replay.unknown_context 2 "unknown context 'wayland'" ${REPLAY} ${HOSTILE}/capture --backend gl --context wayland)
string(REPEAT "null," 1000 NULLS)
hostile_case(cli.a_thousand_backends 2 "a list of at most 16" $<TARGET_FILE:pacemark> --backend ${NULLS}null --frames 1)
hostile_case(cli.memory_budget_too_small 2 "flag '--memory-budget' expects a size of at least 16M" $<TARGET_FILE:pacemark> --memory-budget 1K)
hostile_case(cli.memory_budget_refuses_a_mesh 1 "past the memory budget of 16 MiB (--memory-budget sets it)"
             $<TARGET_FILE:pacemark> --memory-budget 16M --backend null --frames 1 --warmup 0 --quiet --mesh ${HOSTILE}/indices.gltf)
