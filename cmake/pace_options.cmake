# Compiler settings for the project's own targets: strict warnings as errors, and the
# sanitizer build selected by PACE_SANITIZE. Dependencies are included as system headers,
# so their warnings never fail the build.

add_library(pace_options INTERFACE)
# Descriptors and commands are filled with designated initialisers where an omitted field means
# its default (as in sokol_gfx); GCC before 14 warns about exactly that, so that one check is off.
target_compile_options(pace_options INTERFACE -Wall -Wextra -Wpedantic -Werror -Wno-missing-field-initializers)

if(PACE_SANITIZE STREQUAL "address")
  target_compile_options(pace_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                -fno-sanitize-recover=undefined)
  target_link_options(pace_options INTERFACE -fsanitize=address,undefined)
elseif(PACE_SANITIZE STREQUAL "thread")
  target_compile_options(pace_options INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(pace_options INTERFACE -fsanitize=thread)
elseif(PACE_SANITIZE STREQUAL "fuzzer")
  # The libFuzzer build (clang): every library instrumented for coverage, ASan and UBSan; the
  # fuzz targets add libFuzzer's main (fuzz/CMakeLists.txt).
  target_compile_options(pace_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                                                -fno-sanitize-recover=undefined)
  target_link_options(pace_options INTERFACE -fsanitize=address,undefined)
elseif(NOT PACE_SANITIZE STREQUAL "")
  message(FATAL_ERROR "PACE_SANITIZE must be empty, 'address', 'thread' or 'fuzzer', not '${PACE_SANITIZE}'")
endif()
