# frenetkit_vtk: the VTK adapter (C interface, C++ inside). The only target
# that touches VTK; VTK is linked PRIVATELY so users of the C header need no
# VTK headers or flags of their own.
enable_language(CXX)

# Where is VTK 9? Either a normal VTK 9 install (VTK_DIR, CMAKE_PREFIX_PATH,
# or a system package) or the VTK that ships inside ParaView's development
# package (Debian/Ubuntu: paraview-dev installs its vtk-config.cmake under
# <libdir>/cmake/paraview-5.x/vtk). The ParaView locations are only HINTS:
# find_package's own search order comes first.
set(_fk_vtk_hints)
foreach(_pattern
    "/usr/lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.*/vtk"
    "/usr/lib/*/cmake/paraview-5.*/vtk"
    "/usr/lib/cmake/paraview-5.*/vtk"
    "/usr/local/lib/cmake/paraview-5.*/vtk")
  file(GLOB _fk_found LIST_DIRECTORIES true "${_pattern}")
  list(APPEND _fk_vtk_hints ${_fk_found})
endforeach()
list(REMOVE_DUPLICATES _fk_vtk_hints)
# Newest ParaView first (paraview-5.11 before paraview-5.10).
list(SORT _fk_vtk_hints COMPARE NATURAL ORDER DESCENDING)

# Modules: CommonCore/CommonDataModel (arrays, vtkPolyData), CommonMisc
# (vtkErrorCode, the writer's failures), IOXML (vtkXMLPolyDataWriter), IOCore
# (vtkZLib/LZ4/LZMADataCompressor). The benchmark's peer
# (bench/vtk_peer.cxx) adds FiltersCore for itself.
set(_fk_vtk_components CommonCore CommonDataModel CommonMisc IOCore IOXML)
find_package(VTK 9 CONFIG COMPONENTS ${_fk_vtk_components} HINTS ${_fk_vtk_hints})
if(NOT VTK_FOUND)
  message(FATAL_ERROR
    "frenetkit: FK_WITH_VTK is ON but no VTK 9 with the components "
    "${_fk_vtk_components} was found. Install a VTK 9 development package (or "
    "ParaView's, e.g. Debian's paraview-dev), point VTK_DIR at the folder "
    "holding vtk-config.cmake, or configure with -DFK_WITH_VTK=OFF.")
endif()
message(STATUS "frenetkit: VTK ${VTK_VERSION} from ${VTK_DIR}")

# The adapter, one job per file: poly.cxx builds a poly (poly.h),
# poly_write.cxx writes it (poly_write.h), poly_read.cxx hands it back
# (poly_read.h); poly_internal.h and vtk_messages.h are what they share.
# frames_vtp.c, rotation_vtp.c: frames, rotation curves and surfaces ->
# .vtp, plain C on top of the adapter, both through vtp_util.c.
add_library(frenetkit_vtk poly.cxx poly_write.cxx poly_read.cxx vtp_util.c frames_vtp.c
            rotation_vtp.c)
add_library(frenetkit::frenetkit_vtk ALIAS frenetkit_vtk)
set_target_properties(frenetkit_vtk PROPERTIES
  CXX_STANDARD 17
  CXX_STANDARD_REQUIRED ON
  CXX_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(frenetkit_vtk PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
set(_fk_cxx_warnings -Wall -Wextra -Wpedantic)
if(FK_WERROR)
  list(APPEND _fk_cxx_warnings -Werror)
endif()
target_compile_options(frenetkit_vtk PRIVATE ${_fk_cxx_warnings})
target_link_libraries(frenetkit_vtk PUBLIC frenetkit)
target_link_libraries(frenetkit_vtk PRIVATE
  VTK::CommonCore VTK::CommonDataModel VTK::CommonMisc VTK::IOCore VTK::IOXML)
# VTK's object factories (vtkObjectFactory overrides) are registered by
# vtk_module_autoinit; none of our classes needs an override, but keep VTK's
# documented pattern so that a module that does need one works.
vtk_module_autoinit(TARGETS frenetkit_vtk MODULES
  VTK::CommonCore VTK::CommonDataModel VTK::CommonMisc VTK::IOCore VTK::IOXML)

