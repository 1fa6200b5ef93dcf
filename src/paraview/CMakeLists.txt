# The ParaView plugin FrenetKit (issue 12): the library's frames, with their
# error bars, as ParaView filters. Built with FK_WITH_PARAVIEW (ON) against
# ParaView's development files (Debian's paraview-dev 5.11), by default
# wherever they are found.
#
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
find_package(ParaView 5.11 QUIET COMPONENTS RemotingCore)
if(NOT ParaView_FOUND)
  message(STATUS "frenetkit: no ParaView development files (Debian: paraview-dev): "
                 "the plugin FrenetKit is not built")
  return()
endif()
message(STATUS "frenetkit: ParaView ${ParaView_VERSION} (plugin FrenetKit)")
set(PARAVIEW_USE_QT OFF)

paraview_plugin_scan(PLUGIN_FILES "${CMAKE_CURRENT_SOURCE_DIR}/plugin/paraview.plugin"
  ENABLE_BY_DEFAULT ON PROVIDES_PLUGINS _fk_plugins REQUIRES_MODULES _fk_required)
foreach(module IN LISTS _fk_required)
  if(NOT TARGET "${module}")
    message(FATAL_ERROR "frenetkit: the ParaView plugin needs ${module}")
  endif()
endforeach()
# The plugin lands in the build tree as lib/paraview-5.11/plugins/FrenetKit/
# FrenetKit.so and installs there under the prefix: ParaView's own layout,
# which PV_PLUGIN_PATH and Tools > Manage Plugins find.
set(_fk_saved_bsl ${BUILD_SHARED_LIBS})
set(BUILD_SHARED_LIBS ON) # LoadPlugin needs a shared object
paraview_plugin_build(
  RUNTIME_DESTINATION "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "${PARAVIEW_PLUGIN_SUBDIR}"
  PLUGINS_COMPONENT runtime
  INSTALL_HEADERS OFF
  DISABLE_XML_DOCUMENTATION ON
  PLUGINS ${_fk_plugins})
set(BUILD_SHARED_LIBS ${_fk_saved_bsl})
