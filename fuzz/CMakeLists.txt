# libFuzzer targets, one per parser (clang, PACE_SANITIZE=fuzzer): ./pace.sh fuzz [SECONDS]
# builds them in build-fuzz/ and runs each from its seed corpus in fuzz/corpus/NAME.
function(pace_fuzzer name)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
endfunction()

pace_fuzzer(obj_text pace_assets)
pace_fuzzer(obj_file pace_assets)
pace_fuzzer(config pace_config)
pace_fuzzer(stream_text pace_stream)
pace_fuzzer(stream_binary pace_device)
pace_fuzzer(image pace_base)
pace_fuzzer(capture pace_capture)
pace_fuzzer(gltf pace_assets)
# pacemark's command line (the sweep flags among it), its options compiled in.
pace_fuzzer(options pace_device)
target_sources(fuzz_options PRIVATE ${PROJECT_SOURCE_DIR}/bench/pacemark/options.cpp)
