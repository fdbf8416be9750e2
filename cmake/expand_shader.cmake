# cmake -DIN=<shader> -DOUT=<expanded shader> -DLAYOUT=<instance_layout.h> -DARRAYS=<instance_arrays.h>
#       -DCULL_LAYOUT=<gpu_cull_layout.h> -P expand_shader.cmake
# Splices shaders/pace.glsl in place of `#include "pace.glsl"`, the instance layout (the C header
# device/include/pace/device/instance_layout.h, shared with C++) in place of its include there,
# and the GPU culling's headers shared with C++ (frame/include/pace/frame/instance_arrays.h,
# frame/src/gpu_cull_layout.h) in place of theirs in the shader, with #line directives so that
# compiler messages give the line in the original file (source string 0), in pace.glsl (1),
# instance_layout.h (2), instance_arrays.h (3) or gpu_cull_layout.h (4).

# Replaces the first `#include "<name>"` line of `text` by `content` (source string `id`), then
# resumes the including file's numbering (source string `parent`). Sets `out` in the caller.
function(splice text name content id parent out)
  set(line "#include \"${name}\"\n")
  string(FIND "${text}" "${line}" at)
  if(at EQUAL -1)
    set(${out} "${text}" PARENT_SCOPE)
    return()
  endif()
  string(SUBSTRING "${text}" 0 ${at} before)
  string(LENGTH "${line}" inc_len)
  math(EXPR after_at "${at} + ${inc_len}")
  string(SUBSTRING "${text}" ${after_at} -1 after)
  string(REGEX MATCHALL "\n" newlines "${before}")
  list(LENGTH newlines lines_before)
  math(EXPR next_line "${lines_before} + 2")
  set(${out} "${before}#line 1 ${id}\n${content}#line ${next_line} ${parent}\n${after}" PARENT_SCOPE)
endfunction()

file(READ ${IN} text)
get_filename_component(dir ${IN} DIRECTORY)
file(READ ${dir}/pace.glsl common)
file(READ ${LAYOUT} layout)
splice("${common}" "instance_layout.h" "${layout}" 2 1 common)
if(COMMON)
  # pace.glsl alone, as source string 1: what an application program's include is replaced by.
  file(WRITE ${OUT} "#line 1 1\n${common}")
  return()
endif()
splice("${text}" "pace.glsl" "${common}" 1 0 text)
file(READ ${ARRAYS} arrays)
splice("${text}" "instance_arrays.h" "${arrays}" 3 0 text)
file(READ ${CULL_LAYOUT} cull_layout)
splice("${text}" "gpu_cull_layout.h" "${cull_layout}" 4 0 text)
file(WRITE ${OUT} "${text}")
