include(GoogleTest)

# Models the tests draw and import (a two-joint skinned column).
add_library(pace_test_models STATIC support/skinned_column.cpp)
target_link_libraries(pace_test_models PUBLIC pace_assets)
target_include_directories(pace_test_models PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)

# Unit tests: every core concept, on the null backend. Each test case is its own ctest test.
add_executable(pace_unit_tests
  unit/test_camera.cpp
  unit/test_capture.cpp
  unit/test_command_stream.cpp
  unit/test_crowd_parallel.cpp
  unit/test_cull_grid.cpp
  unit/test_determinism.cpp
  unit/test_first_fit.cpp
  unit/test_handle.cpp
  unit/test_hostile_inputs.cpp
  unit/test_image.cpp
  unit/test_image_diff.cpp
  unit/test_obj_import.cpp
  unit/test_pacemark.cpp
  unit/test_budget.cpp
  unit/test_svg_plot.cpp ${PROJECT_SOURCE_DIR}/bench/pacemark/svg_plot.cpp
  unit/test_profiler.cpp
  unit/test_radix_sort.cpp
  unit/test_registry.cpp
  unit/test_render_queue.cpp
  unit/test_renderer.cpp
  unit/test_sort_key.cpp
  unit/test_validating_backend.cpp
  unit/test_submission_list.cpp
  unit/test_instance_record.cpp
  unit/test_crowd_walkers.cpp
  unit/test_instance_cull.cpp
  unit/test_level_pick.cpp
  unit/test_set_records.cpp
  unit/test_byte_mask.cpp
  unit/test_rasterizer_memory.cpp
  unit/test_instance_set.cpp
  unit/test_placed_set.cpp
  unit/test_composite.cpp
  unit/test_lod_generate.cpp
  unit/test_render_thread.cpp
  unit/test_renderer_config.cpp
  unit/test_gltf.cpp
  unit/test_gltf_packed.cpp
  unit/test_gltf_materials.cpp
  unit/test_gltf_rig.cpp
  unit/test_animation_bake.cpp
)
target_compile_definitions(pace_unit_tests PRIVATE PACE_FUZZ_CORPUS_DIR="${CMAKE_SOURCE_DIR}/fuzz/corpus"
                           PACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(pace_unit_tests PRIVATE pace_frame pace_compare pace_config pace_scenes pace_capture pace_test_models PkgConfig::stb meshoptimizer::meshoptimizer GTest::gtest_main)
# The tests of GPU culling, placed sets, the cull arithmetic and the crowd's step reach private headers.
target_include_directories(pace_unit_tests PRIVATE ${PROJECT_SOURCE_DIR}/frame/src ${PROJECT_SOURCE_DIR}/scenes/src)
gtest_discover_tests(pace_unit_tests
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 60)

# The parallel tests, also in their own executable with the label parallel: the TSan build
# (./pace.sh test --sanitize=thread) runs these.
add_executable(pace_parallel_tests unit/test_crowd_parallel.cpp unit/test_cull_grid.cpp unit/test_determinism.cpp
               unit/test_radix_sort.cpp unit/test_render_thread.cpp)
target_link_libraries(pace_parallel_tests PRIVATE pace_frame pace_scenes GTest::gtest_main)
gtest_discover_tests(pace_parallel_tests
  TEST_PREFIX parallel.
  PROPERTIES LABELS parallel
  DISCOVERY_TIMEOUT 60)

# The ASan+UBSan runs of the GPU tests preload this (./pace.sh test --sanitize): it keeps Mesa's
# drivers loaded until LeakSanitizer has looked, so tests/sanitizers/lsan.supp can name them.
if(PACE_SANITIZE STREQUAL "address")
  add_library(pace_keep_loaded MODULE sanitizers/keep_loaded.cpp)
  set_target_properties(pace_keep_loaded PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
endif()

# The headless backend cases every GPU test runs on.
add_library(pace_test_support STATIC support/backend_cases.cpp support/scene_kit.cpp support/app_vulkan.cpp)
target_link_libraries(pace_test_support PUBLIC pace_frame pace_test_models pace_gl pace_vk)
target_compile_definitions(pace_test_support PUBLIC PACE_HAVE_GL PACE_HAVE_VK)
target_include_directories(pace_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)

# Backend tests (label backend): one fixture, every headless backend and context built.
pkg_check_modules(glfw3 REQUIRED IMPORTED_TARGET glfw3)
add_executable(pace_backend_tests
  backend/backend_fixture.cpp
  backend/test_pixels.cpp
  backend/test_pacemark_image.cpp
  backend/test_baselines.cpp
  backend/test_profile_zones.cpp
  backend/test_pipeline_determinism.cpp
  backend/test_showcase.cpp
  backend/test_allocation_failures.cpp
  backend/test_capture_replay.cpp
  backend/test_impostor.cpp
  backend/test_resize.cpp
  backend/test_programs.cpp
  backend/test_float_textures.cpp
  backend/test_compute.cpp
  backend/test_composite_pass.cpp
  backend/test_multi_device.cpp
  backend/test_gpu_culling.cpp
  backend/test_target_formats.cpp
  backend/test_app_objects.cpp
)
target_include_directories(pace_backend_tests PRIVATE ${PROJECT_SOURCE_DIR}/frame/src)  # gpu_culling.hpp
pkg_check_modules(osmesa REQUIRED IMPORTED_TARGET osmesa)
target_link_libraries(pace_backend_tests PRIVATE PkgConfig::glfw3 PkgConfig::osmesa pace_test_support pace_baselines pace_scenes pace_compare pace_capture
                      GTest::gtest_main)
gtest_discover_tests(pace_backend_tests
  PROPERTIES LABELS backend
  DISCOVERY_TIMEOUT 60)

# The conformance suite (label conformance): every scene of the table on every headless case,
# judged against the other backends, the goldens in tests/golden and the scenes' computed pixels.
# The same library drives build/bin/pace-conformance.
add_subdirectory(${PROJECT_SOURCE_DIR}/conformance ${CMAKE_BINARY_DIR}/conformance)

add_executable(pace_conformance_tests conformance/test_conformance.cpp conformance/test_oracles.cpp)
target_link_libraries(pace_conformance_tests PRIVATE pace_conformance GTest::gtest_main)
gtest_discover_tests(pace_conformance_tests
  PROPERTIES LABELS conformance
  DISCOVERY_TIMEOUT 60)

# The guide's code is compiled code: every snippet of docs/guide.md must be in a source the
# build compiles (label unit).
add_test(NAME docs.guide_snippets_are_compiled
         COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/docs/guide.md
                 "-DSOURCES=${PROJECT_SOURCE_DIR}/examples/hello.cpp|${PROJECT_SOURCE_DIR}/examples/window.cpp|${PROJECT_SOURCE_DIR}/examples/example_window.hpp|${PROJECT_SOURCE_DIR}/examples/vulkan_app.cpp|${PROJECT_SOURCE_DIR}/examples/custom_shader.cpp|${PROJECT_SOURCE_DIR}/scenes/src/crowd.cpp"
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_snippets.cmake)
set_tests_properties(docs.guide_snippets_are_compiled PROPERTIES LABELS unit)
add_test(NAME docs.readme_snippets_are_compiled
         COMMAND ${CMAKE_COMMAND} -DDOC=${PROJECT_SOURCE_DIR}/README.md "-DSOURCES=${PROJECT_SOURCE_DIR}/examples/hello.cpp"
                 -P ${PROJECT_SOURCE_DIR}/cmake/check_snippets.cmake)
set_tests_properties(docs.readme_snippets_are_compiled PROPERTIES LABELS unit)

# The house's rules (cmake/check_layers.cmake): includes only one floor down or within a
# library, public headers only under include/pace/LIB/ and including only public headers, and
# pace/pace.hpp complete (label unit).
add_test(NAME docs.layers_are_one_way COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${PROJECT_SOURCE_DIR}/cmake/check_layers.cmake)
set_tests_properties(docs.layers_are_one_way PROPERTIES LABELS unit)
# Every Vulkan call that returns a VkResult has it checked (tests/lint/vk_results_checked.sh).
find_file(PACE_VULKAN_CORE_H vulkan/vulkan_core.h)
if(TARGET pace_vk AND PACE_VULKAN_CORE_H)
  file(GLOB VK_SOURCES ${PROJECT_SOURCE_DIR}/backend_vk/src/*.cpp ${PROJECT_SOURCE_DIR}/backend_vk/src/*.hpp)
  add_test(NAME docs.vk_results_are_checked
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint/vk_results_checked.sh ${PACE_VULKAN_CORE_H} ${VK_SOURCES})
  set_tests_properties(docs.vk_results_are_checked PROPERTIES LABELS unit)
endif()
# Pace's programs fix the order of their arithmetic, so GL and Vulkan compute the same bits
# (tests/lint/shader_arithmetic_order.sh).
file(GLOB PACE_SHADER_SOURCES ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag
     ${PROJECT_SOURCE_DIR}/shaders/*.comp)
add_test(NAME docs.shaders_fix_their_arithmetic_order
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/lint/shader_arithmetic_order.sh ${PACE_SHADER_SOURCES})
set_tests_properties(docs.shaders_fix_their_arithmetic_order PROPERTIES LABELS unit)
# docs/programs.md is pace-programs' output: regenerated and compared.
add_test(NAME docs.programs_are_listed
         COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:pace-programs> -DDOC=${PROJECT_SOURCE_DIR}/docs/programs.md
                 -DOUT=${CMAKE_CURRENT_BINARY_DIR}/programs.md -P ${PROJECT_SOURCE_DIR}/cmake/check_generated_doc.cmake)
set_tests_properties(docs.programs_are_listed PROPERTIES LABELS docs)  # not unit: the sanitizer builds do not build the tool

# The two tools' command lines (label conformance).
set(GOLDEN ${CMAKE_CURRENT_SOURCE_DIR}/golden)
function(tool_cli_test name code pattern)
  add_test(NAME cli.${name} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh ${code} "${pattern}" ${ARGN})
  set_tests_properties(cli.${name} PROPERTIES LABELS "conformance;cli")
endfunction()
tool_cli_test(compare.equal 0 "against ${GOLDEN}/clear.png: equal"
              $<TARGET_FILE:pace-compare> ${GOLDEN}/clear.png ${GOLDEN}/clear.png)
tool_cli_test(compare.differs 1 "differs: 4096 of 4096 pixels"
              $<TARGET_FILE:pace-compare> ${GOLDEN}/clear.png ${GOLDEN}/texture_nearest.png
              --diff ${CMAKE_CURRENT_BINARY_DIR}/cli/clear-diff.png)
# Two images of a lit sphere a channel apart in places (gl and vk before their programs fixed
# the order of their arithmetic).
set(LAMBERT ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/lambert)
tool_cli_test(compare.within_tolerance 0 "within tolerance: 0 of 9216 pixels"
              $<TARGET_FILE:pace-compare> ${LAMBERT}-gl-mesa22.png ${LAMBERT}-vk-mesa22.png --tolerance 1)
tool_cli_test(compare.over_tolerance 1 "differs:"
              $<TARGET_FILE:pace-compare> ${LAMBERT}-gl-mesa22.png ${LAMBERT}-vk-mesa22.png)
tool_cli_test(compare.edge_shift 0 "4 excused by the edge shift"
              $<TARGET_FILE:pace-compare> ${GOLDEN}/debug_bounds-gl.png ${GOLDEN}/debug_bounds-vk.png --shift 1)
tool_cli_test(compare.json 1 "\"differing_pixels\": 4096"
              $<TARGET_FILE:pace-compare> ${GOLDEN}/clear.png ${GOLDEN}/texture_nearest.png --json)
tool_cli_test(compare.size_mismatch 2 "sizes differ: 64x64 against 16x16; images of different sizes cannot be compared"
              $<TARGET_FILE:pace-compare> ${GOLDEN}/clear.png ${GOLDEN}/srgb_target.png)
tool_cli_test(compare.unreadable 2 "no-such.png"
              $<TARGET_FILE:pace-compare> ${GOLDEN}/clear.png ${GOLDEN}/no-such.png)
tool_cli_test(compare.bad_tolerance 2 "flag '--tolerance' expects an integer 0..255, got 'lots'"
              $<TARGET_FILE:pace-compare> ${GOLDEN}/clear.png ${GOLDEN}/clear.png --tolerance lots)
tool_cli_test(compare.nan_fraction 2 "flag '--max-fraction' expects a fraction 0..1, got 'nan'"
              $<TARGET_FILE:pace-compare> ${GOLDEN}/clear.png ${GOLDEN}/clear.png --max-fraction nan)
# An 18-byte TGA that claims 16384x16384: PNG only by default, and over the size limit if asked.
set(CLAIM ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/claim.tga)
tool_cli_test(compare.tga_refused 2 "claim.tga: not a PNG file" $<TARGET_FILE:pace-compare> ${CLAIM} ${CLAIM})
tool_cli_test(compare.tga_over_limit 2 "16384x16384 is over the limit" $<TARGET_FILE:pace-compare> ${CLAIM} ${CLAIM} --any-format)
tool_cli_test(conformance.empty_scene 2 "flag '--scene' needs at least one name" $<TARGET_FILE:pace-conformance> --scene ",")
tool_cli_test(conformance.empty_backend 2 "flag '--backend' needs at least one name" $<TARGET_FILE:pace-conformance> --backend ",")
tool_cli_test(compare.one_file 2 "expects two images, got 1" $<TARGET_FILE:pace-compare> ${GOLDEN}/clear.png)
tool_cli_test(conformance.list 0 "pacemark_frame0" $<TARGET_FILE:pace-conformance> --list)
tool_cli_test(conformance.unknown_scene 2 "unknown scene 'teapot'; scenes: clear," $<TARGET_FILE:pace-conformance> --scene teapot)
tool_cli_test(conformance.unknown_case 2 "unknown backend case 'dx12'" $<TARGET_FILE:pace-conformance> --backend dx12)
tool_cli_test(conformance.one_scene 0 "conformance: every check passed"
              $<TARGET_FILE:pace-conformance> --scene clear,obj_lambert)
# Conformance on a file: the model on every headless case, its report read in headless chromium
# (4 cases x 2 frames of pictures; a frame of nothing drawn fails).
foreach(asset walker:${PROJECT_SOURCE_DIR}/assets/models/walker.gltf:0:PASS:8
              textured_quad:${PROJECT_SOURCE_DIR}/conformance/data/textured_quad.obj:0:PASS:8
              morph_triangle:${CMAKE_CURRENT_SOURCE_DIR}/cli/data/morph_triangle.glb:0:PASS:8
              walker_with_hat:${CMAKE_CURRENT_SOURCE_DIR}/cli/data/walker_with_hat.gltf:0:PASS:8
              turned_away:${CMAKE_CURRENT_SOURCE_DIR}/cli/data/turned_away.obj:1:FAIL:8)
  string(REPLACE ":" ";" parts "${asset}")
  list(GET parts 0 name)
  list(GET parts 1 path)
  list(GET parts 2 code)
  list(GET parts 3 verdict)
  list(GET parts 4 images)
  add_test(NAME cli.conformance.file.${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/asset_report.sh $<TARGET_FILE:pace-conformance> ${path} ${code} ${verdict} ${images})
  set_tests_properties(cli.conformance.file.${name} PROPERTIES LABELS "conformance;cli")
endforeach()
tool_cli_test(conformance.file.unreadable 2 "no-such.gltf" $<TARGET_FILE:pace-conformance> ${CMAKE_CURRENT_BINARY_DIR}/no-such.gltf)
tool_cli_test(conformance.file.not_a_model 2 "not a model Pace reads (.gltf, .glb or .obj)"
              $<TARGET_FILE:pace-conformance> ${GOLDEN}/clear.png)
tool_cli_test(conformance.file.no_such_clip 2 "no clip named 'fly' (its clips: walk, idle)"
              $<TARGET_FILE:pace-conformance> ${PROJECT_SOURCE_DIR}/assets/models/walker.gltf --clip fly)
tool_cli_test(conformance.file.frames 2 "flag '--frames' needs a count from 1 to 64, got '0'"
              $<TARGET_FILE:pace-conformance> ${PROJECT_SOURCE_DIR}/assets/models/walker.gltf --frames 0)
tool_cli_test(conformance.file.report_name 2 "--out with a FILE names the report, DIR/NAME.html"
              $<TARGET_FILE:pace-conformance> ${PROJECT_SOURCE_DIR}/assets/models/walker.gltf --out ${CMAKE_CURRENT_BINARY_DIR}/report.txt)
tool_cli_test(conformance.file.flags_without_file 2 "--frames, --size and --clip go with a FILE"
              $<TARGET_FILE:pace-conformance> --frames 2)

# Window tests (label window): a real GLFW window; pace.sh runs the suite under Xvfb.
add_executable(pace_window_tests window/test_glfw_window.cpp window/test_crowd_window.cpp window/test_app_window.cpp)
target_link_libraries(pace_window_tests PRIVATE PkgConfig::glfw3 pace_test_support pace_gl pace_vk pace_scenes GTest::gtest_main)
gtest_discover_tests(pace_window_tests
  PROPERTIES LABELS window RUN_SERIAL TRUE
  DISCOVERY_TIMEOUT 60)

# Frames over MPI ranks (label distributed; built when CMake finds MPI): the composited frame
# equals one rank's and the in-process devices' to the bit, for 2, 3 and 4 ranks, both splits, gl
# and vk, the Pacemark grid and the crowd; the compositor on hard layers; failures named.
if(TARGET pacemark AND PACE_HAVE_MPI)
  add_executable(pace_composite_ranks distributed/composite_ranks.cpp)
  target_link_libraries(pace_composite_ranks PRIVATE pace_distributed)
  # mpirun refuses root unless told; CI's containers run as root.
  set(MPI_ENV OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
              OMPI_MCA_hwloc_base_binding_policy=none
              OMPI_MCA_btl_vader_single_copy_mechanism=none VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation)
  set(MPI_OUT ${CMAKE_CURRENT_BINARY_DIR}/distributed)
  foreach(n 2 3 4 5)
    add_test(NAME distributed.compositor.ranks${n}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${n} $<TARGET_FILE:pace_composite_ranks>)
    set_tests_properties(distributed.compositor.ranks${n} PROPERTIES LABELS distributed ENVIRONMENT "${MPI_ENV}" TIMEOUT 120)
  endforeach()
  foreach(backend gl vk)
    foreach(split sort-last sort-first)
      foreach(n 2 3 4)
        add_test(NAME distributed.pacemark.${backend}.${split}.ranks${n}
                 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/distributed/frames.sh ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:pacemark>
                         ${MPI_OUT}/pacemark-${backend}-${split}-${n} ${n} ${split} ${backend}
                         --frames 3 --warmup 1 --size 320x180 --instances 8000)
        add_test(NAME distributed.crowd.${backend}.${split}.ranks${n}
                 COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/distributed/frames.sh ${MPIEXEC_EXECUTABLE} $<TARGET_FILE:pacemark>
                         ${MPI_OUT}/crowd-${backend}-${split}-${n} ${n} ${split} ${backend}
                         --scene crowd --instances 2000 --frames 2 --warmup 3 --size 320x180)
        set_tests_properties(distributed.pacemark.${backend}.${split}.ranks${n} distributed.crowd.${backend}.${split}.ranks${n}
                             PROPERTIES LABELS distributed ENVIRONMENT "${MPI_ENV}" TIMEOUT 300)
      endforeach()
    endforeach()
  endforeach()
  # Faults: a rank whose backend fails, one killed mid-run, one that stops answering. Each run
  # ends on every rank, with the rank named; none hangs (the timeout is 2 s).
  set(EXPECT_MPI ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
  set(FAULT_RUN ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 3 $<TARGET_FILE:pacemark> --distributed sort-last
                --frames 5 --warmup 1 --size 160x90 --instances 2000 --quiet --timeout 2)
  add_test(NAME distributed.fault.rank_past_the_run COMMAND ${EXPECT_MPI} 2 "flag '--fault' names rank 5; the run has ranks 0 to 2"
           ${FAULT_RUN} --fault 5:die@1)
  set_tests_properties(distributed.fault.rank_past_the_run PROPERTIES LABELS distributed ENVIRONMENT "${MPI_ENV}" TIMEOUT 60)
  add_test(NAME distributed.fault.create COMMAND ${EXPECT_MPI} 1 "rank 0: the run ends: rank 1: backend 'gl' not created"
           ${FAULT_RUN} --fault 1:create)
  add_test(NAME distributed.fault.die COMMAND ${EXPECT_MPI} 137 "process rank 2 with PID"
           ${FAULT_RUN} --fault 2:die@3)
  add_test(NAME distributed.fault.hang COMMAND ${EXPECT_MPI} 1 "no answer within 2.0 s from rank 2"
           ${FAULT_RUN} --fault 2:hang@3)
  set_tests_properties(distributed.fault.create distributed.fault.die distributed.fault.hang
                       PROPERTIES LABELS distributed ENVIRONMENT "${MPI_ENV}" TIMEOUT 60)
endif()

# Inputs that cost more than they declare: refused within their budgets (tests/hostile).
if(TARGET pacemark AND PACE_BUILD_TOOLS)  # pace-replay is made in tools/, after tests/
  add_subdirectory(hostile)
endif()

# Content as packers write it, and the writer against the Khronos validator (tests/content).
if(TARGET pacemark AND PACE_BUILD_TOOLS)
  add_subdirectory(content)
endif()

# The pacemark command line: exit codes and messages for good and bad input.
if(TARGET pacemark)
  set(EXPECT ${CMAKE_CURRENT_SOURCE_DIR}/cli/expect.sh)
  # Tests of the command line itself run on the null backend (label unit); those about the GL
  # backend's own errors carry the backend label.
  function(pacemark_cli_test name code pattern)
    add_test(NAME cli.pacemark.${name} COMMAND ${EXPECT} ${code} "${pattern}" $<TARGET_FILE:pacemark> ${ARGN})
    set_tests_properties(cli.pacemark.${name} PROPERTIES LABELS "unit;cli")
  endfunction()
  function(pacemark_gl_cli_test name code pattern)
    add_test(NAME cli.pacemark.gl.${name} COMMAND ${EXPECT} ${code} "${pattern}" $<TARGET_FILE:pacemark> ${ARGN})
    set_tests_properties(cli.pacemark.gl.${name} PROPERTIES LABELS "backend;cli")
  endfunction()
  set(OUT ${CMAKE_CURRENT_BINARY_DIR}/cli)
  file(MAKE_DIRECTORY ${OUT})
  file(WRITE ${OUT}/broken.obj "v 0 0 0\nv 1 0 0\nf 1 2 3\n")
  pacemark_cli_test(help 0 "usage: pacemark" --help)
  pacemark_gl_cli_test(list_backends 0 "context osmesa: Mesa off-screen (default) — works" --list-backends)
  pacemark_cli_test(unknown_flag 2 "unknown flag '--bogus'" --bogus)
  pacemark_cli_test(bad_instances 2 "flag '--instances' expects a whole number of instances from 1 to 16777216, got 'many'"
                    --instances many)
  pacemark_cli_test(zero_frames 2 "flag '--frames' expects a positive integer, got '0'" --frames 0)
  pacemark_cli_test(bad_size 2 "flag '--size' expects WxH" --size 1280)
  pacemark_cli_test(missing_value 2 "flag '--backend' needs a value" --backend)
  pacemark_cli_test(unknown_backend 2 "unknown backend 'nope'; available: null, gl" --backend nope)
  pacemark_cli_test(missing_mesh 1 "no-such.obj: cannot open the OBJ: no such file"
                    --backend null --mesh ${OUT}/no-such.obj --frames 1 --warmup 0)
  pacemark_cli_test(malformed_mesh 1 "broken.obj:3: face refers to vertex 3 but the file defines 2"
                    --backend null --mesh ${OUT}/broken.obj --frames 1 --warmup 0)
  pacemark_cli_test(null_has_no_pixels 1 "draws nothing" --backend null --frames 1 --warmup 0 --out ${OUT}/null.png)
  pacemark_gl_cli_test(unknown_context 2 "gl: unknown context 'wgl'; available: osmesa, egl, zink, glfw"
                       --context wgl --frames 1 --warmup 0)
  add_test(NAME cli.pacemark.gl.glfw_without_display
           COMMAND ${EXPECT} 1 "no display (DISPLAY is not set); headless, use the osmesa or egl context"
                   env -u DISPLAY -u WAYLAND_DISPLAY $<TARGET_FILE:pacemark> --context glfw --frames 1 --warmup 0)
  set_tests_properties(cli.pacemark.gl.glfw_without_display PROPERTIES LABELS "backend;cli")
  pacemark_gl_cli_test(writes_png 0 "image        ${OUT}/gl.png" --frames 1 --warmup 0 --size 160x90 --out ${OUT}/gl.png)
  pacemark_gl_cli_test(compare 0 "pixels differing from pace: ideal 0, naive 0"
                       --compare --frames 2 --warmup 0 --size 160x90)
  pacemark_gl_cli_test(vk_compare 0 "pixels differing from pace: ideal 0, naive 0"
                       --backend vk --compare --frames 2 --warmup 0 --size 160x90)
  add_test(NAME cli.pacemark.vk.baselines_validation_clean
           COMMAND ${EXPECT} 0 "!Validation Error" env VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation
                   $<TARGET_FILE:pacemark> --backend vk --compare --frames 2 --warmup 0 --size 160x90)
  set_tests_properties(cli.pacemark.vk.baselines_validation_clean PROPERTIES LABELS "backend;cli")
  pacemark_gl_cli_test(vk_naive_report 0 "\"draw_calls\": 5"
                       --backend vk --mode naive --frames 2 --warmup 0 --size 160x90 --report ${OUT}/vk-naive.json --quiet
                       --print-report)
  pacemark_gl_cli_test(gl_state_by_kind 0 "\"state.program\": 1.0"
                       --frames 2 --warmup 0 --size 160x90 --report ${OUT}/gl-state.json --quiet --print-report)
  pacemark_gl_cli_test(vk_unknown_device 1 "vk: no device '7'; devices:" --backend vk --device 7 --frames 1)
  add_test(NAME cli.pacemark.vk.validation_clean
           COMMAND ${EXPECT} 0 "!vk validation" env VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation
                   $<TARGET_FILE:pacemark> --backend vk --frames 3 --warmup 0 --size 160x90)
  set_tests_properties(cli.pacemark.vk.validation_clean PROPERTIES LABELS "backend;cli")
  add_test(NAME cli.pacemark.vk.no_driver
           COMMAND ${EXPECT} 1 "vk: no Vulkan 1.3 driver found"
                   env VK_ICD_FILENAMES=${OUT}/no-such-icd.json $<TARGET_FILE:pacemark> --backend vk --frames 1)
  set_tests_properties(cli.pacemark.vk.no_driver PROPERTIES LABELS "backend;cli")
  pacemark_gl_cli_test(gl_and_vk_agree 0 "pixels differing from gl's image: 0 (the pacemark scene)" --backend gl,vk --frames 1 --warmup 0)
  pacemark_gl_cli_test(showcase_gl_and_vk_agree 0 "pixels differing from gl's image: 0 (the showcase scene)"
                       --backend gl,vk --scene showcase --frames 1 --warmup 0)
  # The crowd scene.
  pacemark_cli_test(crowd_reports_levels 0 "\"lod_instances\": ["
                    --backend null --scene crowd --instances 2000 --frames 2 --warmup 0 --report ${OUT}/crowd.json --quiet
                    --print-report)
  pacemark_cli_test(crowd_lod_off_draws_level_0 0 ", 1: 0, 2: 0 instances (--lod off"
                    --backend null --scene crowd --instances 2000 --frames 1 --warmup 0 --lod off)
  pacemark_cli_test(crowd_flag_needs_crowd 2 "flag '--lod' belongs to the crowd scene; add '--scene crowd'" --lod off)
  pacemark_cli_test(crowd_bad_lod 2 "flag '--lod' expects on, off or colors, got 'maybe'" --scene crowd --lod maybe)
  pacemark_cli_test(crowd_thresholds_out_of_order 2 "flag '--lod-pixels' expects two decreasing pixel sizes"
                    --scene crowd --lod-pixels 20,40)
  pacemark_cli_test(crowd_bad_animation 2 "flag '--animation' expects on or off, got 'maybe'" --scene crowd --animation maybe)
  pacemark_cli_test(crowd_skeleton_needs_crowd 2 "flag '--show-skeleton' belongs to the crowd scene; add '--scene crowd'"
                    --show-skeleton)
  pacemark_cli_test(crowd_bad_bake_rate 2 "flag '--bake-rate' expects frames per second from 1 to 240, got '0'"
                    --scene crowd --bake-rate 0)
  pacemark_cli_test(crowd_walker_from_the_committed_gltf 0 "500 instances of"
                    --backend null --scene crowd --mesh ${PROJECT_SOURCE_DIR}/assets/models/walker.gltf --instances 500
                    --frames 2 --warmup 0 --show-skeleton)
  pacemark_cli_test(crowd_malformed_gltf 1 "broken.gltf: accessor 5 (mesh 0 'body' primitive 0 POSITION): no such accessor"
                    --backend null --scene crowd --mesh ${CMAKE_CURRENT_SOURCE_DIR}/cli/data/broken.gltf --frames 1 --warmup 0)
  # A backend list draws the scene its flags describe, as a single run does (frame 0: the
  # showcase's HUD prints the measured frame times after it).
  foreach(scene_flags "pacemark" "crowd;--lod;colors" "crowd;--culling;gpu;--buildings;4;--occlusion;on" "showcase")
    string(REPLACE ";" "_" case_name "${scene_flags}")
    string(REPLACE "-" "" case_name "${case_name}")
    add_test(NAME cli.pacemark.list_draws_the_scene.${case_name}
             COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/cli/list_draws_the_scene.sh $<TARGET_FILE:pacemark> --scene ${scene_flags}
                     --instances 2000 --frames 1 --warmup 0 --size 320x180)
    set_tests_properties(cli.pacemark.list_draws_the_scene.${case_name} PROPERTIES LABELS "unit;cli")
  endforeach()
  # GL and Vulkan on the crowd at its defaults (10,000 agents, 1280x720), and at 100,000.
  pacemark_gl_cli_test(crowd_bind_pose_gl_and_vk_agree 0 "pixels differing from gl's image: 0 (the crowd scene)"
                       --backend gl,vk --scene crowd --animation off --frames 1 --warmup 0)
  pacemark_gl_cli_test(crowd_100k_gl_and_vk_agree 0 "pixels differing from gl's image: 0 (the crowd scene)"
                       --backend gl,vk --scene crowd --instances 100000 --frames 1 --warmup 0 --size 320x180)
  pacemark_gl_cli_test(crowd_lod_colors_gl_and_vk_agree 0 "pixels differing from gl's image: 0 (the crowd scene)"
                       --backend gl,vk --scene crowd --lod colors --instances 3000 --frames 1 --warmup 0 --size 640x360)
  pacemark_gl_cli_test(crowd_gpu_culled_gl_and_vk_agree 0 "pixels differing from gl's image: 0 (the crowd scene)"
                       --backend gl,vk --scene crowd --culling gpu --buildings 8 --occlusion on --frames 3 --warmup 0
                       --size 640x360)
  pacemark_cli_test(crowd_no_baselines 2 "flag '--scene crowd' draws an instance set" --scene crowd --compare)
  pacemark_gl_cli_test(crowd_gl_zink_and_vk_agree 0 "pixels differing from gl's image: 0 (the crowd scene)"
                       --backend gl,gl:zink,vk --scene crowd --frames 1 --warmup 0)
  add_test(NAME cli.pacemark.vk.crowd_validation_clean
           COMMAND ${EXPECT} 0 "!vk validation" env VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation
                   $<TARGET_FILE:pacemark> --backend vk --scene crowd --instances 3000 --frames 3 --warmup 0 --size 160x90)
  set_tests_properties(cli.pacemark.vk.crowd_validation_clean PROPERTIES LABELS "backend;cli")
  pacemark_cli_test(compare_needs_gl_or_vk 2 "flag '--compare' needs --backend gl or vk" --backend null --compare)
  pacemark_gl_cli_test(egl_report 0 "\"draw_calls\": 6"
                       --context egl --frames 2 --warmup 0 --size 160x90 --report ${OUT}/egl.json --quiet --print-report)
  pacemark_cli_test(sweep_writes_csv_json_svg 0 "report ${OUT}/sweep.json, table ${OUT}/sweep.csv, plot ${OUT}/sweep.svg"
                    --backend null --sweep instances=1000,8000 --frames 2 --warmup 0 --report ${OUT}/sweep.json)
  pacemark_cli_test(sweep_threads 0 "speedup at 2 threads"
                    --backend null --sweep threads=1,2 --instances 8000 --frames 2 --warmup 0 --report ${OUT}/threads.json)
  pacemark_cli_test(bad_sweep 2 "flag '--sweep' expects instances=N,N,... (up to 16777216) or threads=N,N,... (up to 1024), at most 256 points, got 'frames=3'"
                    --backend null --sweep frames=3)
  pacemark_cli_test(sweep_needs_one_backend 2 "flag '--sweep' measures the pace mode on one backend"
                    --backend null,gl --sweep instances=10)
  pacemark_cli_test(trace_written 0 "trace        ${OUT}/trace.json"
                    --backend null --frames 3 --warmup 1 --trace ${OUT}/trace.json)
  pacemark_cli_test(profile_names_bottleneck 0 "bottleneck   CPU-bound in"
                    --backend null --instances 8000 --frames 3 --warmup 0)
  pacemark_cli_test(devices_split_needs_devices 2 "flag '--split' shares the frame between devices: add '--devices N'"
                    --split sort-first)
  pacemark_cli_test(devices_not_showcase 2 "flag '--devices' draws the pacemark grid or the crowd scene on several devices"
                    --devices 2 --scene showcase)
  pacemark_gl_cli_test(devices_crowd 0 "image equal to one device's"
                       --devices 2 --scene crowd --instances 500 --frames 2 --warmup 0 --size 160x90)
  pacemark_cli_test(distributed_bad_split 2 "flag '--distributed' expects sort-last or sort-first, got 'sideways'"
                    --distributed sideways)
  pacemark_cli_test(distributed_not_showcase 2 "flag '--distributed' draws the pacemark grid or the crowd scene over MPI"
                    --distributed sort-last --scene showcase)
  pacemark_cli_test(fault_needs_distributed 2 "flag '--fault' injects a failure into a distributed run"
                    --fault 1:create)
  pacemark_cli_test(fault_bad 2 "flag '--fault' expects RANK:create, RANK:die@FRAME or RANK:hang@FRAME, got '1:explode'"
                    --distributed sort-last --fault 1:explode)
  pacemark_cli_test(devices_bad_count 2 "flag '--devices' expects 1 to 16, got '17'" --devices 17)
  pacemark_gl_cli_test(devices_sort_last 0 "image equal to one device's"
                       --devices 3 --frames 2 --warmup 0 --size 160x90 --instances 2000)
  pacemark_gl_cli_test(devices_sort_first_vk 0 "\"split\": \"sort-first\""
                       --backend vk --devices 2 --split sort-first --frames 2 --warmup 0 --size 160x90 --instances 2000
                       --report ${OUT}/devices.json --quiet --print-report)
  pacemark_gl_cli_test(vk_counters 0 "\"submissions\": 1.0"
                       --backend vk --frames 2 --warmup 0 --size 160x90 --report ${OUT}/vk.json --quiet --print-report)
  pacemark_gl_cli_test(gl_counters 0 "\"gl_calls\""
                       --frames 2 --warmup 0 --size 160x90 --report ${OUT}/gl.json --quiet --print-report)
  pacemark_cli_test(pipeline_threaded_report 0 "\"pipeline\": \"threaded\""
                    --backend null --pipeline threaded --frames 3 --warmup 1 --report ${OUT}/threaded.json --quiet
                    --print-report)
  pacemark_cli_test(intermediary_report 0 "\"parts\": 2"
                    --backend null --intermediary 100 --frames 2 --warmup 0 --report ${OUT}/intermediary.json --quiet
                    --print-report)
  pacemark_cli_test(pipelines_side_by_side 0 "; last streams identical"
                    --backend null --pipeline serial,threaded --instances 8000 --frames 20 --warmup 1)
  pacemark_gl_cli_test(showcase_png 0 "image        ${OUT}/showcase.png"
                       --scene showcase --frames 2 --warmup 0 --size 160x90 --out ${OUT}/showcase.png)
  file(WRITE ${OUT}/showcase-config.json "{\n  \"passes\": [\n    { \"type\": \"sky_box\", \"zenith\": [0.9, 0.4, 0.2] },\n    { \"type\": \"world\", \"clear\": [] },\n    { \"type\": \"hud\", \"enabled\": false }\n  ]\n}\n")
  file(WRITE ${OUT}/showcase-bad.json "{\n  \"passes\": [\n    { \"type\": \"world\" },\n    { \"type\": \"bloom\" }\n  ]\n}\n")
  pacemark_gl_cli_test(showcase_config 0 "image        ${OUT}/showcase-config.png"
                       --scene showcase --config ${OUT}/showcase-config.json --frames 1 --warmup 0 --size 160x90
                       --out ${OUT}/showcase-config.png)
  pacemark_cli_test(showcase_bad_config 1 "showcase-bad.json:4: pass 2: unknown pass type \"bloom\" (known:"
                    --backend null --scene showcase --config ${OUT}/showcase-bad.json --frames 1)
  pacemark_cli_test(config_needs_showcase 2 "flag '--config' configures the showcase's passes"
                    --config ${OUT}/showcase-config.json)
  pacemark_cli_test(showcase_without_baselines 2 "flag '--scene showcase' renders the showcase"
                    --scene showcase --compare)
  pacemark_cli_test(bad_pipeline 2 "flag '--pipeline' expects serial, threaded or serial,threaded, got 'async'"
                    --pipeline async)
  pacemark_gl_cli_test(threaded_window_refused 2 "must be driven from the thread that made it"
                       --pipeline threaded --context glfw --frames 1)
  # Hostile command lines: refused at once with the reason, or a run-time failure named.
  pacemark_cli_test(too_many_instances 2 "flag '--instances' expects a whole number of instances from 1 to 16777216, got '4000000000'"
                    --backend null --instances 4000000000)
  pacemark_cli_test(too_large_size 2 "each side from 1 to 8192, got '16384x16384'" --size 16384x16384)
  pacemark_cli_test(sweep_too_many_threads 2 "flag '--sweep' expects" --backend null --sweep threads=100000)
  pacemark_cli_test(null_takes_no_context 2 "null: takes no context (got 'egl')" --backend null --context egl --frames 1)
  pacemark_cli_test(null_takes_no_device 2 "null: takes no device (got '0')" --backend null --device 0 --frames 1)
  pacemark_gl_cli_test(gl_takes_no_device 2 "gl: takes no device (got '0')" --device 0 --frames 1)
  pacemark_gl_cli_test(out_to_full_disk 1 "cannot write /dev/full" --frames 1 --warmup 0 --size 64x64 --out /dev/full)
  pacemark_cli_test(report_to_full_disk 1 "--report: cannot write /dev/full"
                    --backend null --frames 1 --warmup 0 --report /dev/full --quiet)
  pacemark_cli_test(sweep_report_to_full_disk 1 "cannot write /dev/full"
                    --backend null --sweep instances=10 --frames 1 --warmup 0 --report /dev/full)
  pacemark_cli_test(mesh_device_refused 1 "/dev/zero: not a regular file"
                    --backend null --mesh /dev/zero --frames 1 --warmup 0)
  pacemark_cli_test(config_device_refused 1 "/dev/zero: not a regular file"
                    --backend null --scene showcase --config /dev/zero --frames 1 --warmup 0)
  pacemark_cli_test(bad_soak 2 "flag '--soak' expects minutes, above 0 and at most 1440, got '0'" --soak 0)
  pacemark_cli_test(soak_one_backend 2 "flag '--soak' runs one backend and one pipeline" --soak 1 --backend gl,vk)
  pacemark_cli_test(validate_counts_live_objects 0 "live objects buffers 3  textures 0  pipelines 1  parameter_blocks 6  render_targets 0"
                    --backend null --validate --frames 3 --warmup 0)
  pacemark_cli_test(report_932 0 "\"visible_instances\": 932"
                    --backend null --instances 8000 --warmup 0 --frames 1 --report ${OUT}/r.json --quiet --print-report)
  # Capture and replay: a frame taken by pacemark, drawn again by pace-replay.
  pacemark_cli_test(resubmit_times_its_stage 0 "CPU-bound in resubmit"
                    --backend null --instances 200000 --frames 3 --warmup 1 --threads 1 --resubmit)
  pacemark_cli_test(precompiled_culls_as_submitted_once 0 "\"visible_instances\": 932"
                    --backend null --instances 8000 --warmup 0 --frames 1 --report ${OUT}/p.json --quiet --print-report --precompiled)
  pacemark_cli_test(resubmit_not_with_showcase 2 "flag '--resubmit' changes how the pacemark scene's crowd"
                    --backend null --scene showcase --resubmit)
  pacemark_cli_test(resubmit_or_precompiled 2 "flags '--resubmit' and '--precompiled' exclude each other"
                    --backend null --resubmit --precompiled)
  pacemark_cli_test(capture_one_run 2 "flag '--capture' captures one run's last frame" --capture ${OUT}/c --backend gl,vk)
  add_test(NAME cli.replay.null_round_trip
           COMMAND ${EXPECT} 0 "null  median" bash -c "rm -rf '${OUT}/capture-null' && '$<TARGET_FILE:pacemark>' --backend null --instances 500 --frames 2 --warmup 0 --capture '${OUT}/capture-null' --quiet && '$<TARGET_FILE:pace-replay>' '${OUT}/capture-null' --backend null --frames 3")
  set_tests_properties(cli.replay.null_round_trip PROPERTIES LABELS "unit;cli")
  add_test(NAME cli.replay.gl_capture_on_vk
           COMMAND ${EXPECT} 0 "against the captured image: equal" bash -c "rm -rf '${OUT}/capture-gl' && '$<TARGET_FILE:pacemark>' --backend gl --size 64x36 --frames 2 --warmup 0 --capture '${OUT}/capture-gl' --quiet && '$<TARGET_FILE:pace-replay>' '${OUT}/capture-gl' --backend vk --out '${OUT}/capture-gl-on-vk.png'")
  set_tests_properties(cli.replay.gl_capture_on_vk PROPERTIES LABELS "backend;cli")
  function(replay_cli_test name code pattern)
    add_test(NAME cli.replay.${name} COMMAND ${EXPECT} ${code} "${pattern}" $<TARGET_FILE:pace-replay> ${ARGN})
    set_tests_properties(cli.replay.${name} PROPERTIES LABELS "unit;cli")
  endfunction()
  file(MAKE_DIRECTORY ${OUT}/capture-broken)
  file(WRITE ${OUT}/capture-broken/capture.json "{\"pace_capture\": 1, \"width\": 8, \"height\": 8, \"backend\": \"null\", \"device\": \"\", \"resources\": [{\"kind\": \"texture\"}]}")
  file(WRITE ${OUT}/capture-broken/data.bin "")
  file(WRITE ${OUT}/capture-broken/frame.pace "")
  replay_cli_test(help 0 "usage: pace-replay DIR" --help)
  replay_cli_test(no_folder 2 "no capture folder given" --backend null)
  replay_cli_test(unknown_flag 2 "unknown flag '--bogus'" ${OUT} --bogus)
  replay_cli_test(bad_frames 2 "flag '--frames' expects a whole number from 1 to 100000, got '0'" ${OUT} --frames 0)
  replay_cli_test(unknown_backend 2 "unknown backend 'dx12'" ${OUT} --backend dx12)
  replay_cli_test(empty_backend_list 2 "flag '--backend' needs at least one name" ${OUT} --backend ",")
  replay_cli_test(missing_folder 1 "no-such-capture: not a capture folder" ${OUT}/no-such-capture --backend null)
  replay_cli_test(broken_capture 1 "capture.json: resource 0: missing 'handle'" ${OUT}/capture-broken --backend null)
endif()

# The examples, run as a user runs them (label window: they open windows, under Xvfb).
if(PACE_BUILD_EXAMPLES)
  add_test(NAME examples.run COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/examples/run.sh ${CMAKE_BINARY_DIR}/bin
                                     ${CMAKE_CURRENT_BINARY_DIR}/examples-out)
  set_tests_properties(examples.run PROPERTIES LABELS window RUN_SERIAL TRUE)
endif()

# The CI's sanitizer and Debug builds are unity builds (CMAKE_UNITY_BUILD, ./pace.sh): these
# test sources each keep helpers of the same names in their own anonymous namespaces, so they
# compile one by one.
set_target_properties(pace_backend_tests pace_window_tests PROPERTIES UNITY_BUILD OFF)
