# One test program per module: tests/<layer>/test_<module>.c, registered as
# <layer>.test_<module>. Each exits with its number of failures (the
# GeographicLib convention) and shares tests/common (check.h: CHECK and
# friends, and the closed forms several tests use).
function(fk_layer_tests layer)
  file(GLOB _srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/test_*.c)
  foreach(src ${_srcs})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/common/check.c)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/common)
    target_compile_options(${name} PRIVATE ${FK_WARNINGS})
    target_link_libraries(${name} PRIVATE ${ARGN})
    add_test(NAME ${layer}.${name} COMMAND ${name} ${FK_TEST_ARGS_${name}})
  endforeach()
endfunction()
fk_layer_tests(core frenetkit)
fk_layer_tests(chapter frenetkit)
if(FK_SANITIZE)
  target_compile_definitions(test_frames_property PRIVATE N_RANDOM=6)
endif()
if(FK_WITH_VTK)
  # io: the table and GPX readers (frenetkit_io) and the command line's
  # text output (frenetkit_textout: the CSV table, %.17g)
  set(FK_TEST_ARGS_test_csv_table ${CMAKE_CURRENT_BINARY_DIR}/csv_out)
  fk_layer_tests(io frenetkit_textout)
  set_tests_properties(io.test_gpx PROPERTIES TIMEOUT 300)
endif()

foreach(dir consumer)
  add_subdirectory(${dir})
endforeach()
if(FK_WITH_VTK)
  foreach(dir vtk expr geo cli paraview)
    add_subdirectory(${dir})
  endforeach()
endif()

# Issue 10's figures for measured tracks (tests/gps/README.md):
# test_track_gps.py FRENETKIT, exit status = number of failed assertions,
# on synthetic GPS logs of a random road family (gps_synth.py), read as
# GPX: every claiming sample's truth inside its bar, and the median radius
# and lateral g errors within the issue's 20 % and 0.05 g.
if(FK_WITH_VTK)
  find_program(FK_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH)
  if(NOT FK_PYTHON3)
    find_program(FK_PYTHON3 python3 REQUIRED)
  endif()
  add_test(NAME gps.track_accuracy
    COMMAND ${FK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/gps/test_track_gps.py
            $<TARGET_FILE:frenetkit_cli> --format gpx)
  set_tests_properties(gps.track_accuracy PROPERTIES TIMEOUT 300)
endif()
