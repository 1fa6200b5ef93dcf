# frenetkit_gpx: the tracks and routes of GPX 1.0 / 1.1 files
# (frenetkit/gpx.h), read by streaming through expat (C; Debian:
# libexpat1-dev, pkg-config expat). The only target that touches expat; it
# is linked PRIVATELY, so users of the header need no expat headers or
# flags. C11, like the core.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EXPAT IMPORTED_TARGET expat)
if(NOT EXPAT_FOUND)
  message(FATAL_ERROR
    "frenetkit: FK_WITH_VTK is ON, and the GPX reader (frenetkit_gpx) needs "
    "expat, which pkg-config cannot find (expat.pc). Install it (Debian: "
    "apt-get install libexpat1-dev, or run scripts/ensure-deps.sh), point "
    "PKG_CONFIG_PATH at its expat.pc, or configure with -DFK_WITH_VTK=OFF.")
endif()
message(STATUS "frenetkit: expat ${EXPAT_VERSION}")

add_library(frenetkit_gpx gpx.c)
add_library(frenetkit::frenetkit_gpx ALIAS frenetkit_gpx)
set_target_properties(frenetkit_gpx PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(frenetkit_gpx PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_options(frenetkit_gpx PRIVATE ${FK_WARNINGS})
target_link_libraries(frenetkit_gpx PUBLIC frenetkit)
target_link_libraries(frenetkit_gpx PRIVATE PkgConfig::EXPAT)
