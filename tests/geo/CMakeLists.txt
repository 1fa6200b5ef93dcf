# Tests of the GeographicLib adapter (frenetkit_geo): each program exits with
# its number of failures.
foreach(name test_geo test_geo_frames)
  add_executable(${name} ${name}.c ${PROJECT_SOURCE_DIR}/tests/common/check.c)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
  target_compile_options(${name} PRIVATE ${FK_WARNINGS})
  target_link_libraries(${name} PRIVATE frenetkit::frenetkit_geo)
  add_test(NAME geo.${name} COMMAND ${name})
endforeach()
