# Does find_package(ParaView) work on this machine? (src/paraview asks,
# in a CMake run of its own.)
cmake_minimum_required(VERSION 3.20)
project(frenetkit_paraview_probe LANGUAGES C CXX)
include(${CMAKE_CURRENT_SOURCE_DIR}/../find_paraview.cmake)
