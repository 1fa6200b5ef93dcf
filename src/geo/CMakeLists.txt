# frenetkit_geo: geodesics, rhumb lines and local east-north-up frames on the
# WGS84 ellipsoid (frenetkit/geo/geo.h), a C interface over GeographicLib (C++;
# Debian: libgeographiclib-dev, pkg-config geographiclib). The only target
# that touches GeographicLib; it is linked PRIVATELY, so users of the C
# header need no GeographicLib headers or flags.
find_package(PkgConfig REQUIRED)
pkg_check_modules(GEOGRAPHICLIB IMPORTED_TARGET geographiclib)
if(NOT GEOGRAPHICLIB_FOUND)
  message(FATAL_ERROR
    "frenetkit: FK_WITH_VTK is ON, and the CLI's geodesic, rhumb and aircraft "
    "commands need GeographicLib, which pkg-config cannot find (geographiclib.pc). "
    "Install it (Debian: apt-get install libgeographiclib-dev, or run "
    "scripts/ensure-deps.sh), point PKG_CONFIG_PATH at its geographiclib.pc, or "
    "configure with -DFK_WITH_VTK=OFF.")
endif()
message(STATUS "frenetkit: GeographicLib ${GEOGRAPHICLIB_VERSION}")

add_library(frenetkit_geo geo.cxx aircraft_path.c)
add_library(frenetkit::frenetkit_geo ALIAS frenetkit_geo)
set_target_properties(frenetkit_geo PROPERTIES
  CXX_STANDARD 17
  CXX_STANDARD_REQUIRED ON
  CXX_EXTENSIONS OFF
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(frenetkit_geo PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
set(_fk_geo_warnings -Wall -Wextra -Wpedantic -Wfloat-conversion -Wshadow)
if(FK_WERROR)
  list(APPEND _fk_geo_warnings -Werror)
endif()
target_compile_options(frenetkit_geo PRIVATE ${_fk_geo_warnings})
target_link_libraries(frenetkit_geo PUBLIC frenetkit)
target_link_libraries(frenetkit_geo PRIVATE PkgConfig::GEOGRAPHICLIB)
