# CLI tests: exit status, stdout, stderr and the files left behind, for each
# case; report values against closed forms. Debian's own python3 (the one
# on PATH may be another interpreter).
find_program(FK_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT FK_PYTHON3)
  find_program(FK_PYTHON3 python3 REQUIRED)
endif()
# Every CLI test is a script tests/cli/test_cmd_<what>.py FRENETKIT, using
# clitest.py, registered as cli.<what>; its exit status is its number of
# failures. A regression's script is named after what it asserts, and its
# docstring names the bug it guards against.
file(GLOB FK_CLI_SCRIPTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_cmd_*.py)
foreach(script ${FK_CLI_SCRIPTS})
  get_filename_component(name ${script} NAME_WE)
  string(REPLACE "test_cmd_" "" name ${name})
  add_test(NAME cli.${name} COMMAND ${FK_PYTHON3} ${script} $<TARGET_FILE:frenetkit_cli>)
endforeach()

# The derivation of the accuracy `verify` demands of the library's
# derivatives (VACC_D12, VACC_D3 in src/chapter/claims/claims.h),
# re-measured: order-8 differences at any balanced step. Not a CLI test (it
# does not run frenetkit), so not a test_cmd_ script.
add_test(NAME cli.verify_accuracy_window
  COMMAND ${FK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/order8_window.py)

# valgrind-clean: no invalid access, no uninitialised read, no leak, on a
# successful run and on a refused one (not under the sanitizers, which
# cannot share a process with valgrind). Every run goes through
# valgrind_run.py STATUS, which passes only if the program's exit status is
# exactly STATUS and valgrind printed nothing (its errors turn the status
# into 99). Not CTest's WILL_FAIL for the refused run: WILL_FAIL inverts the
# verdict, FAIL_REGULAR_EXPRESSION matches included, so "==123== Invalid
# read" with exit 99 used to pass. cli.valgrind_selftest proves the failure
# path: valgrind_run.py must fail on a program with each kind of error.
find_program(FK_VALGRIND valgrind)
if(FK_VALGRIND AND NOT FK_SANITIZE)
  set(_fk_vg_opts --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite -q)
  # _fk_vg STATUS: the command prefix for a run that must exit STATUS
  macro(_fk_vg_prefix status)
    set(_fk_vg ${FK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/valgrind_run.py ${status}
        ${FK_VALGRIND} ${_fk_vg_opts} -- $<TARGET_FILE:frenetkit_cli>)
  endmacro()
  # helix: analysed, exit 0; line: no Frenet frame anywhere, refused, exit 1
  foreach(case "helix;0" "line;1")
    list(GET case 0 curve)
    list(GET case 1 status)
    _fk_vg_prefix(${status})
    add_test(NAME cli.valgrind_${curve}
      COMMAND ${_fk_vg} analyze ${curve} -n 300 -o ${CMAKE_CURRENT_BINARY_DIR}/valgrind_out)
    set_tests_properties(cli.valgrind_${curve} PROPERTIES TIMEOUT 300)
  endforeach()
  # The newer commands, each once on a successful run.
  _fk_vg_prefix(0)
  add_test(NAME cli.valgrind_track COMMAND ${_fk_vg} track
           ${PROJECT_SOURCE_DIR}/curves/examples/holding_gps.csv --csv
           -o ${CMAKE_CURRENT_BINARY_DIR}/valgrind_out)
  add_test(NAME cli.valgrind_ride COMMAND ${_fk_vg} analyze coaster -n 300 --speed 3 --lift
           --heartline 1.1 -o ${CMAKE_CURRENT_BINARY_DIR}/valgrind_out)
  add_test(NAME cli.valgrind_geodesic COMMAND ${_fk_vg} geodesic --from 40.6,-73.8
           --to 51.6,-0.5 -n 300 -o ${CMAKE_CURRENT_BINARY_DIR}/valgrind_out)
  add_test(NAME cli.valgrind_aircraft COMMAND ${_fk_vg} aircraft -n 8000 --speed 120
           -o ${CMAKE_CURRENT_BINARY_DIR}/valgrind_out)
  set_tests_properties(cli.valgrind_track cli.valgrind_ride cli.valgrind_geodesic
                       cli.valgrind_aircraft PROPERTIES TIMEOUT 600)
  # The failure path: a program that exits 1 after an invalid read, an
  # uninitialised branch or a leak must fail valgrind_run.py 1; the same
  # program without an error must pass it.
  add_executable(valgrind_selftest_bad ${CMAKE_CURRENT_SOURCE_DIR}/valgrind_selftest_bad.c)
  target_compile_options(valgrind_selftest_bad PRIVATE ${FK_WARNINGS})
  add_test(NAME cli.valgrind_selftest
    COMMAND ${FK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/valgrind_selftest.py
            ${FK_VALGRIND} $<TARGET_FILE:valgrind_selftest_bad>)
  set_tests_properties(cli.valgrind_selftest PROPERTIES TIMEOUT 120)
endif()
