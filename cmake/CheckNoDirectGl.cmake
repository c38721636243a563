# cmake -DNM=... -DFILES="a;b" -P CheckNoDirectGl.cmake
# Fails when an object or archive has an undefined gl* symbol: every GL call must go through
# the loader's proreff_gl_* pointers, never bind to libOSMesa's (or libGL's) exports.
foreach(f ${FILES})
  execute_process(COMMAND ${NM} -u ${f} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "nm failed on ${f}")
  endif()
  string(REGEX MATCHALL "[ \t]U gl[A-Z][A-Za-z0-9_]*" hits "${out}")
  if(hits)
    list(REMOVE_DUPLICATES hits)
    message(FATAL_ERROR "${f} calls GL directly: ${hits}")
  endif()
  message(STATUS "${f}: no direct gl* calls")
endforeach()
