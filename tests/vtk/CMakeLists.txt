# Tests of the VTK adapter (frenetkit_vtk):
#   vtk.writer         the C program test_vtk_writer writes sample files into
#                      ${CMAKE_CURRENT_BINARY_DIR}/out and checks the error
#                      paths of the API (exit status = number of failures);
#                      it also runs the benchmark's VTK-alone peer
#                      (bench/vtk_peer.h), whose files are read back too;
#   vtk.writer_readback  /usr/bin/python3 + vtkmodules reads them back and
#                      compares names, sizes, types and values exactly.
# vtk.writer_clean empties the output folder first (a ctest fixture), so a
# stale file from an earlier run can never satisfy the read-back.

set(_fk_vtk_out ${CMAKE_CURRENT_BINARY_DIR}/out)

add_executable(test_vtk_writer test_vtk_writer.c ${PROJECT_SOURCE_DIR}/tests/common/check.c)
target_include_directories(test_vtk_writer PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_options(test_vtk_writer PRIVATE ${FK_WARNINGS})
target_link_libraries(test_vtk_writer PRIVATE frenetkit::frenetkit_vtk frenetkit_vtk_peer)

add_test(NAME vtk.writer_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${_fk_vtk_out})
set_tests_properties(vtk.writer_clean PROPERTIES FIXTURES_SETUP fk_vtk_clean)

add_test(NAME vtk.writer COMMAND test_vtk_writer ${_fk_vtk_out})
set_tests_properties(vtk.writer PROPERTIES
  FIXTURES_REQUIRED fk_vtk_clean
  FIXTURES_SETUP fk_vtk_files
  # The test asks for 2^50 points on purpose to see FK_VTK_ENOMEM; under
  # ASan the allocator must return NULL instead of aborting.
  ENVIRONMENT "ASAN_OPTIONS=allocator_may_return_null=1")

# The read-back needs a Python that can import vtkmodules and numpy. On
# Debian/Ubuntu that is /usr/bin/python3 (python3-vtk9 or python3-paraview),
# not necessarily the python3 first on PATH. Override with -DFK_VTK_PYTHON=...
set(FK_VTK_PYTHON /usr/bin/python3 CACHE FILEPATH
    "Python interpreter that can import vtkmodules and numpy (VTK read-back tests)")
if(EXISTS "${FK_VTK_PYTHON}")
  add_test(NAME vtk.writer_readback
    COMMAND ${FK_VTK_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/check_vtk_writer.py ${_fk_vtk_out})
else()
  # Never skip silently: a CI without the reader must not pass.
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/missing_python.cmake
    "message(FATAL_ERROR \"FK_VTK_PYTHON='${FK_VTK_PYTHON}' does not exist: "
    "set -DFK_VTK_PYTHON to a Python that can import vtkmodules and numpy\")\n")
  add_test(NAME vtk.writer_readback
    COMMAND ${CMAKE_COMMAND} -P ${CMAKE_CURRENT_BINARY_DIR}/missing_python.cmake)
endif()
set_tests_properties(vtk.writer_readback PROPERTIES FIXTURES_REQUIRED "fk_vtk_clean;fk_vtk_files")


