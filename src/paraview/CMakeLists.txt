# The ParaView plugin FrenetKit (issue 12): the library's frames, with their
# error bars, as ParaView filters. Built with FK_WITH_PARAVIEW (ON) against
# ParaView's development files (Debian's paraview-dev 5.11), by default
# wherever they are found.
#
# Whether find_package(ParaView) works here is asked first in a separate
# CMake run (probe/): a ParaView package whose own dependencies are missing
# fails with a fatal error, which would stop the whole configuration; the
# plugin is then left out, with the reason, and the rest builds.
if(NOT DEFINED CACHE{FK_PARAVIEW_USABLE})
  execute_process(
    COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/probe -B ${CMAKE_CURRENT_BINARY_DIR}/probe
            -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
    RESULT_VARIABLE _fk_probe OUTPUT_FILE ${CMAKE_CURRENT_BINARY_DIR}/probe.log
    ERROR_FILE ${CMAKE_CURRENT_BINARY_DIR}/probe.log)
  if(_fk_probe EQUAL 0)
    set(FK_PARAVIEW_USABLE ON CACHE INTERNAL "find_package(ParaView) works")
  else()
    set(FK_PARAVIEW_USABLE OFF CACHE INTERNAL "find_package(ParaView) works")
  endif()
endif()
if(NOT FK_PARAVIEW_USABLE)
  message(STATUS "frenetkit: ParaView's development files are missing or incomplete "
                 "(${CMAKE_CURRENT_BINARY_DIR}/probe.log): the plugin FrenetKit is not built "
                 "(once they are installed: cmake -U FK_PARAVIEW_USABLE)")
  return()
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/find_paraview.cmake)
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
