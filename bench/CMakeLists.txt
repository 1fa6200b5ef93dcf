# The benchmark's peer, "VTK alone" (vtk_peer.h): vtkTubeFilter and VTK's
# default writer. Not in the installed library: only frenetkit_bench uses
# it, and tests/vtk's test_vtk_writer checks it. The VTK that src/vtk found
# (VTK_DIR is in the cache), with FiltersCore for the tube filter; its
# imported targets are visible only below the folder that finds them.
find_package(VTK 9 CONFIG REQUIRED COMPONENTS CommonCore CommonDataModel CommonMisc IOXML
             FiltersCore)
add_library(frenetkit_vtk_peer STATIC vtk_peer.cxx)
set_target_properties(frenetkit_vtk_peer PROPERTIES
  CXX_STANDARD 17
  CXX_STANDARD_REQUIRED ON
  CXX_EXTENSIONS OFF)
# vtk_messages.h: VTK's error text captured, as the adapter does it.
target_include_directories(frenetkit_vtk_peer
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
  PRIVATE ${PROJECT_SOURCE_DIR}/src/vtk)
target_compile_options(frenetkit_vtk_peer PRIVATE -Wall -Wextra -Wpedantic
                       $<$<BOOL:${FK_WERROR}>:-Werror>)
target_link_libraries(frenetkit_vtk_peer PRIVATE
  VTK::CommonCore VTK::CommonDataModel VTK::CommonMisc VTK::IOXML VTK::FiltersCore)
vtk_module_autoinit(TARGETS frenetkit_vtk_peer MODULES
  VTK::CommonCore VTK::CommonDataModel VTK::CommonMisc VTK::IOXML VTK::FiltersCore)

# make bench: build/frenetkit_bench (a report, never a test).
add_executable(frenetkit_bench frenetkit_bench.c)
set_target_properties(frenetkit_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_options(frenetkit_bench PRIVATE ${FK_WARNINGS})
target_link_libraries(frenetkit_bench PRIVATE frenetkit frenetkit_vtk frenetkit_vtk_peer)

add_executable(frenetkit_accuracy frenetkit_accuracy.c)
set_target_properties(frenetkit_accuracy PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_options(frenetkit_accuracy PRIVATE ${FK_WARNINGS})
target_link_libraries(frenetkit_accuracy PRIVATE frenetkit)

add_executable(frenetkit_track_bench frenetkit_track_bench.c)
set_target_properties(frenetkit_track_bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_options(frenetkit_track_bench PRIVATE ${FK_WARNINGS})
target_link_libraries(frenetkit_track_bench PRIVATE frenetkit)
