# Text I/O, two targets:
#   frenetkit_io      (installed) track tables (frenetkit/io/track_table.h),
#                     GPX 1.0 / 1.1 by streaming through expat
#                     (frenetkit/io/gpx.h; Debian: libexpat1-dev, pkg-config
#                     expat, linked PRIVATELY so users need no expat headers)
#                     and ISO 8601 times (frenetkit/io/iso8601.h), from
#                     memory and from files. C11.
#   frenetkit_textout (the command line's, not installed) what the commands
#                     write and read: the analysis report, CSV tables, JSON values, output sets
#                     committed together, the track input of `track`, and
#                     the one-line messages of every refusal.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EXPAT IMPORTED_TARGET expat)
if(NOT EXPAT_FOUND)
  message(FATAL_ERROR
    "frenetkit: FK_WITH_VTK is ON, and the GPX reader (frenetkit_io) needs "
    "expat, which pkg-config cannot find (expat.pc). Install it (Debian: "
    "apt-get install libexpat1-dev, or run scripts/ensure-deps.sh), point "
    "PKG_CONFIG_PATH at its expat.pc, or configure with -DFK_WITH_VTK=OFF.")
endif()
message(STATUS "frenetkit: expat ${EXPAT_VERSION}")
add_library(frenetkit_io track_table.c track_file.c gpx.c iso8601.c)
add_library(frenetkit::frenetkit_io ALIAS frenetkit_io)
set_target_properties(frenetkit_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(frenetkit_io PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_options(frenetkit_io PRIVATE ${FK_WARNINGS})
target_link_libraries(frenetkit_io PUBLIC frenetkit)
target_link_libraries(frenetkit_io PRIVATE PkgConfig::EXPAT)

add_library(frenetkit_textout STATIC csv_table.c g17.c json.c message.c output_set.c report.c
            track_input.c)
target_include_directories(frenetkit_textout PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(frenetkit_textout PRIVATE ${FK_WARNINGS})
target_link_libraries(frenetkit_textout PUBLIC frenetkit_io frenetkit_vtk frenetkit)
