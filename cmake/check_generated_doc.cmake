# cmake -DTOOL=<generator> -DDOC=<the committed file> -DOUT=<scratch> -P check_generated_doc.cmake
# A document written by a tool is what the tool writes now: run it, compare, and say how to
# bring the committed file up to date when they differ.
execute_process(COMMAND ${TOOL} ${OUT} RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${TOOL} failed (${rc})")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${OUT} ${DOC} RESULT_VARIABLE differ)
if(NOT differ EQUAL 0)
  message(FATAL_ERROR "${DOC} is not what ${TOOL} writes now; regenerate it: ${TOOL} ${DOC}")
endif()
