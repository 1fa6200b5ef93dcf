# The analyses, rotation curves and surfaces the ParaView checks open: a
# fresh folder each run.
file(REMOVE_RECURSE "${OUT}")
foreach(cmd "analyze;helix" "analyze;twisted_cubic" "analyze;viviani"
            "rotation-curve;ellipse" "rotation-curve;half_circle" "rotation-curve;homotopy"
            "surface;figure_23_1" "surface;figure_23_9" "surface;figure_23_3")
  execute_process(COMMAND "${CLI}" ${cmd} -o "${OUT}" RESULT_VARIABLE rc OUTPUT_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "frenetkit ${cmd} failed (${rc})")
  endif()
endforeach()
