# Content as packers write it (label content): the corpus is made at build time by gltfpack
# (Debian) and glTF-Transform's CLI (the npm registry), from the walker and the textured quad;
# each file is drawn on gl and vk (equal) and against its unpacked original. The Khronos
# glTF-Validator (npm) checks every file Pace's writer produces. ./pace.sh installs the tools:
# the npm ones into PACE_TEST_TOOLS. Where one is missing, a test says which and fails: a
# content test is never skipped.
set(PACE_TEST_TOOLS ${CMAKE_BINARY_DIR}/test-tools CACHE PATH "Where ./pace.sh installs the npm test tools")
find_program(PACE_GLTFPACK gltfpack)
find_program(PACE_NODE node)
set(GLTF_TRANSFORM ${PACE_TEST_TOOLS}/node_modules/.bin/gltf-transform)
set(GLTF_VALIDATOR ${PACE_TEST_TOOLS}/node_modules/gltf-validator)
set(missing "")
if(NOT PACE_GLTFPACK)
  list(APPEND missing "gltfpack (Debian: gltfpack)")
endif()
if(NOT PACE_NODE)
  list(APPEND missing "node (Debian: nodejs)")
endif()
if(NOT EXISTS ${GLTF_TRANSFORM})
  list(APPEND missing "${GLTF_TRANSFORM} (npm: @gltf-transform/cli)")
endif()
if(NOT EXISTS ${GLTF_VALIDATOR})
  list(APPEND missing "${GLTF_VALIDATOR} (npm: gltf-validator)")
endif()
if(missing)
  string(JOIN ", " missing_text ${missing})
  add_test(NAME content.tools_are_installed
           COMMAND ${CMAKE_COMMAND} -E echo "missing: ${missing_text}; ./pace.sh test installs them")
  set_tests_properties(content.tools_are_installed PROPERTIES LABELS content WILL_FAIL TRUE)
  return()
endif()

set(CORPUS ${CMAKE_CURRENT_BINARY_DIR}/corpus)
set(WALKER ${PROJECT_SOURCE_DIR}/assets/models/walker.gltf)
set(QUAD ${PROJECT_SOURCE_DIR}/conformance/data/textured_quad.obj)
add_custom_command(OUTPUT ${CORPUS}/corpus.txt
                   COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.sh ${CORPUS} ${PACE_GLTFPACK} ${GLTF_TRANSFORM} ${WALKER} ${QUAD}
                   DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/make_corpus.sh ${WALKER} ${QUAD}
                   COMMENT "The content corpus: gltfpack and glTF-Transform on the walker and the textured quad")
add_custom_target(content_corpus ALL DEPENDS ${CORPUS}/corpus.txt)

# The corpus, as make_corpus.sh lists it: FILE ORIGINAL SCENE.
set(CORPUS_FILES
    "walker.gltf walker.gltf crowd" "walker.glb walker.gltf crowd" "walker-quantize.glb walker.gltf crowd"
    "walker-meshopt.glb walker.gltf crowd" "walker-resample.glb walker.gltf crowd" "walker-gltfpack.glb walker.gltf crowd"
    "walker-gltfpack-cc.glb walker.gltf crowd" "walker-gltfpack-noq.glb walker.gltf crowd"
    "quad-gltfpack.glb textured_quad.obj showcase" "quad-gltfpack-cc.glb textured_quad.obj showcase"
    "quad-gltfpack-noq.glb textured_quad.obj showcase" "quad-quantize.glb textured_quad.obj showcase"
    "quad-meshopt.glb textured_quad.obj showcase")
# Each original drawn once, for the files compared with it.
add_test(NAME content.originals
         COMMAND sh -c "'${CMAKE_CURRENT_SOURCE_DIR}/check.sh' --original '$<TARGET_FILE:pacemark>' '${CORPUS}' walker.gltf crowd && \
'${CMAKE_CURRENT_SOURCE_DIR}/check.sh' --original '$<TARGET_FILE:pacemark>' '${CORPUS}' textured_quad.obj showcase")
set_tests_properties(content.originals PROPERTIES LABELS content FIXTURES_SETUP content_originals)
foreach(entry ${CORPUS_FILES})
  separate_arguments(parts UNIX_COMMAND "${entry}")
  list(GET parts 0 file)
  list(GET parts 1 original)
  list(GET parts 2 scene)
  add_test(NAME content.${file}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check.sh $<TARGET_FILE:pacemark> $<TARGET_FILE:pace-compare> ${CORPUS}
                   ${file} ${original} ${scene})
  set_tests_properties(content.${file} PROPERTIES LABELS content FIXTURES_REQUIRED content_originals)
  # Conformance on the file as a user runs it: drawn as it means on every headless case, to the bit.
  add_test(NAME content.conformance.${file}
           COMMAND ${PROJECT_SOURCE_DIR}/tests/cli/expect.sh 0 "conformance: every backend drew every frame to the bit"
                   $<TARGET_FILE:pace-conformance> ${CORPUS}/${file} --frames 2 --size 320x240)
  set_tests_properties(content.conformance.${file} PROPERTIES LABELS content)
endforeach()

# Generated tangents against the MikkTSpace reference (the mikktspace package glTF-Transform's
# `tangents` runs), corner by corner.
add_executable(pace-tangent-meshes tangent_meshes.cpp)
target_link_libraries(pace-tangent-meshes PRIVATE pace_assets nlohmann_json::nlohmann_json)
add_test(NAME content.tangents_match_mikktspace
         COMMAND sh -c "'$<TARGET_FILE:pace-tangent-meshes>' '${CMAKE_CURRENT_BINARY_DIR}/tangent-meshes.json' && \
'${PACE_NODE}' '${CMAKE_CURRENT_SOURCE_DIR}/mikktspace.mjs' '${PACE_TEST_TOOLS}' '${CMAKE_CURRENT_BINARY_DIR}/tangent-meshes.json'")
set_tests_properties(content.tangents_match_mikktspace PROPERTIES LABELS content)

# Pace's writer: the walker as pace-character writes it (.gltf and .glb) and the committed file.
set(WRITTEN ${CMAKE_CURRENT_BINARY_DIR}/written)
file(MAKE_DIRECTORY ${WRITTEN})
add_test(NAME content.writer_passes_the_validator
         COMMAND sh -c "'$<TARGET_FILE:pace-character>' '${WRITTEN}/walker.gltf' && '$<TARGET_FILE:pace-character>' '${WRITTEN}/walker.glb' && \
'${PACE_NODE}' '${CMAKE_CURRENT_SOURCE_DIR}/validate.mjs' '${PACE_TEST_TOOLS}' '${WRITTEN}/walker.gltf' '${WRITTEN}/walker.glb' '${WALKER}'")
set_tests_properties(content.writer_passes_the_validator PROPERTIES LABELS content)
