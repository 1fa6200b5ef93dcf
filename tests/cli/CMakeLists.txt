# CLI tests: exit status, stdout, stderr and the files left behind, for each
# case; report values against closed forms. Debian's own python3 (the one
# on PATH may be another interpreter).
find_program(FK_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FK_PYTHON3)
  find_program(FK_PYTHON3 python3 REQUIRED)
endif()
foreach(group usage list bad_input no_partial_output analyze_helix
              analyze_twisted_cubic analyze_viviani)
  add_test(NAME cli.${group}
    COMMAND ${FK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.py
            $<TARGET_FILE:frenetkit_cli> ${group})
endforeach()
