# One test program per module: tests/unit/test_<module>.c. Each exits with its
# number of failures (the GeographicLib convention).
file(GLOB FK_UNIT_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/test_*.c)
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
