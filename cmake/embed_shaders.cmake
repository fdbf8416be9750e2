# cmake -DOUT=<file.cpp> -DSOURCES="a;b" -DNAMES="x;y" -P embed_shaders.cmake
# Writes a C++ table of the expanded shader sources: pace::shader_sources().
set(body "// Generated from shaders/ at build time; do not edit.\n#include \"pace/shaders/shader_sources.hpp\"\n\nnamespace pace {\n\nstd::span<const shader_source> shader_sources() {\n    static const shader_source table[] = {\n")
list(LENGTH SOURCES n)
math(EXPR last "${n} - 1")
foreach(i RANGE ${last})
  list(GET SOURCES ${i} src)
  list(GET NAMES ${i} name)
  file(READ ${src} text)
  string(APPEND body "        {\"${name}\", R\"PACE_GLSL(${text})PACE_GLSL\"},\n")
endforeach()
string(APPEND body "    };\n    return table;\n}\n\n}  // namespace pace\n")
file(WRITE ${OUT}.tmp "${body}")
file(COPY_FILE ${OUT}.tmp ${OUT} ONLY_IF_DIFFERENT)
