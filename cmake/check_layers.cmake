# The house's rules, checked on the sources (ctest: layers):
#  - every library includes only its own headers and those of libraries on lower floors;
#  - a public header (LIB/include/pace/LIB/) includes only public headers (pace/...);
#  - no public header lies outside include/pace/LIB/ (save include/pace/pace.hpp);
#  - pace/pace.hpp includes every public header of the libraries pace::pace links.
#   cmake -DROOT=<source dir> -P cmake/check_layers.cmake
# The floors, lowest first: the drawing in docs/design.md.
set(floors
  base:0:base stream:1:stream compare:1:compare device:2:device window:2:window
  frame:3:frame shaders:3:shaders
  composite:4:composite config:4:config gl:4:backend_gl vk:4:backend_vk
  passes:5:passes capture:5:capture distributed:5:distributed
  assets:6:assets scenes:7:scenes)
set(umbrella base stream device frame composite passes config assets)

set(errors 0)
macro(fail msg)
  message(SEND_ERROR "${msg}")
  math(EXPR errors "${errors} + 1")
endmacro()

foreach(entry IN LISTS floors)
  string(REPLACE ":" ";" parts ${entry})
  list(GET parts 0 lib)
  list(GET parts 1 floor)
  list(GET parts 2 dir)
  set(floor_${lib} ${floor})
  set(dir_${lib} ${dir})
  list(APPEND libs ${lib})
endforeach()

foreach(lib IN LISTS libs)
  set(dir ${ROOT}/${dir_${lib}})
  file(GLOB stray ${dir}/include/pace/*.hpp ${dir}/include/pace/*.h ${dir}/include/pace/*.inc)
  foreach(f IN LISTS stray)
    fail("${f}: a public header outside include/pace/${lib}/")
  endforeach()
  file(GLOB_RECURSE files ${dir}/*.cpp ${dir}/*.hpp ${dir}/*.h ${dir}/*.inc)
  foreach(f IN LISTS files)
    file(STRINGS ${f} includes REGEX "^#include \"")
    string(FIND "${f}" "${dir}/include/" at)
    foreach(inc IN LISTS includes)
      string(REGEX REPLACE "^#include \"([^\"]*)\".*" "\\1" path "${inc}")
      if(path MATCHES "^pace/([a-z_]+)/")
        set(to ${CMAKE_MATCH_1})
        if(NOT DEFINED floor_${to})
          fail("${f}: includes ${path}, of no library")
        elseif(NOT to STREQUAL lib AND NOT floor_${to} LESS floor_${lib})
          fail("${f}: ${lib} (floor ${floor_${lib}}) includes ${path} of ${to} (floor ${floor_${to}}), not below it")
        endif()
      elseif(at EQUAL 0)
        fail("${f}: a public header includes \"${path}\", which is not a public header")
      endif()
    endforeach()
  endforeach()
endforeach()

file(STRINGS ${ROOT}/include/pace/pace.hpp umbrella_includes REGEX "^#include \"")
foreach(lib IN LISTS umbrella)
  file(GLOB headers RELATIVE ${ROOT}/${dir_${lib}}/include ${ROOT}/${dir_${lib}}/include/pace/${lib}/*.hpp
       ${ROOT}/${dir_${lib}}/include/pace/${lib}/*.h)
  foreach(h IN LISTS headers)
    list(FIND umbrella_includes "#include \"${h}\"" found)
    if(found EQUAL -1)
      fail("include/pace/pace.hpp: does not include ${h}")
    endif()
  endforeach()
endforeach()

list(LENGTH libs n)
if(errors GREATER 0)
  message(FATAL_ERROR "layers: ${errors} finding(s)")
endif()
message(STATUS "layers: ${n} libraries, every include one floor down or within, pace.hpp complete")
