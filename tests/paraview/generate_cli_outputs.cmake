# The analyses the ParaView check opens: a fresh folder each run.
file(REMOVE_RECURSE "${OUT}")
foreach(curve helix twisted_cubic viviani)
  execute_process(COMMAND "${CLI}" analyze ${curve} -o "${OUT}" RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "frenetkit analyze ${curve} failed (${rc})")
  endif()
endforeach()
