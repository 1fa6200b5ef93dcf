# A C program that writes analysed frames for ParaView through the installed
# VTK adapter (frenetkit::frenetkit_vtk), found with find_package.
cmake_minimum_required(VERSION 3.20)
project(frenetkit_consumer_vtk LANGUAGES C CXX) # CXX: the adapter is C++ inside
find_package(frenetkit CONFIG REQUIRED)
if(NOT TARGET frenetkit::frenetkit_vtk)
  message(FATAL_ERROR "frenetkit was found but not its VTK adapter")
endif()
add_executable(fk_consumer_vtk main.c)
target_link_libraries(fk_consumer_vtk PRIVATE frenetkit::frenetkit_vtk)
enable_testing()
add_test(NAME fk_consumer_vtk COMMAND fk_consumer_vtk ${CMAKE_CURRENT_BINARY_DIR}/helix.vtp)
