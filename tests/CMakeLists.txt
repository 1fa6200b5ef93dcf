# One test program per module: tests/unit/test_<module>.c. Each exits with its
# number of failures (the GeographicLib convention).
file(GLOB FK_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.c)
# test_gpx needs the GPX reader (frenetkit_gpx: expat), built with the
# text-I/O layer when FK_WITH_VTK is on; it is registered below.
list(FILTER FK_UNIT_TESTS EXCLUDE REGEX "/test_gpx\\.c$")
foreach(src ${FK_UNIT_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src} ${CMAKE_CURRENT_SOURCE_DIR}/unit/check.c)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  target_compile_options(${name} PRIVATE ${FK_WARNINGS})
  target_link_libraries(${name} PRIVATE frenetkit)
  add_test(NAME unit.${name} COMMAND ${name})
endforeach()
if(FK_SANITIZE)
  target_compile_definitions(test_frames_property PRIVATE N_RANDOM=6)
endif()
if(TARGET frenetkit_gpx)
  add_executable(test_gpx unit/test_gpx.c unit/check.c)
  target_include_directories(test_gpx PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  target_compile_options(test_gpx PRIVATE ${FK_WARNINGS})
  target_link_libraries(test_gpx PRIVATE frenetkit::frenetkit_gpx)
  add_test(NAME unit.test_gpx COMMAND test_gpx)
  set_tests_properties(unit.test_gpx PROPERTIES TIMEOUT 300)
endif()

# Tests of the other layers live beside their own CMakeLists so that each
# layer's tests can be read (and skipped) as a unit.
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
