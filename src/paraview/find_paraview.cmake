# find_paraview.cmake -- ParaView for the plugin (src/paraview) and its probe.
# Only RemotingCore is asked for: with no COMPONENTS, find_package(ParaView)
# requires every third-party package of every ParaView module (Qt, FFMPEG,
# HDF5, GDAL, ...: 17 Debian packages beyond the project's); a filter with
# server-manager XML needs none of them. MPI: openmpi-bin puts mpicc on the
# machine without mpi.h, and FindMPI then fails hard although MPI is only an
# optional dependency of RemotingCore; without mpi.h an empty MPI::MPI_C
# stands in (the plugin still links ParaView's libmpi through ParaView).
find_path(FK_MPI_INCLUDE_DIR mpi.h
  PATHS /usr/lib/x86_64-linux-gnu/openmpi/include /usr/include/x86_64-linux-gnu/mpich
  NO_DEFAULT_PATH)
if(NOT FK_MPI_INCLUDE_DIR AND NOT TARGET MPI::MPI_C)
  set(CMAKE_DISABLE_FIND_PACKAGE_MPI ON)
  add_library(MPI::MPI_C INTERFACE IMPORTED)
endif()
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore)
