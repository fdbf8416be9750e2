# Compiler settings for the project's own targets: strict warnings (as errors only in Pace's own
# development builds: PACE_WERROR), an optimised default where an application that adds Pace
# gives no build type, and the sanitizer build selected by PACE_SANITIZE. Dependencies are
# included as system headers, so their warnings never fail the build.
option(PACE_WERROR "Treat Pace's own warnings as errors (on when Pace is the top project)" ${PROJECT_IS_TOP_LEVEL})

add_library(pace_options INTERFACE)
# Pace's public descriptors give every field a default (an application's -Wextra finds no field
# missing from a designated initialiser, tests/package/check.sh builds one); Pace's own code
# fills Vulkan's C structs the same way, which have none, so that one check is off here.
target_compile_options(pace_options INTERFACE -Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
if(PACE_WERROR)
  target_compile_options(pace_options INTERFACE -Werror)
endif()
# A parent with no build type compiles without optimisation (a gl frame takes three times as
# long): Pace's own targets get -O2 there, and the parent is told.
if(NOT PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  message(STATUS "pace: the project sets no CMAKE_BUILD_TYPE; Pace's own libraries are built with -O2 "
                 "(set CMAKE_BUILD_TYPE, e.g. Release or Debug, to choose)")
  target_compile_options(pace_options INTERFACE -O2)
endif()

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
