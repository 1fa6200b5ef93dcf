cmake_minimum_required(VERSION 3.20)
project(frenetkit VERSION 0.1.0 LANGUAGES C)

# C11 without extensions everywhere; C++ only for the adapters.
set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(FK_WERROR "Treat warnings as errors (CI)" OFF)
option(FK_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FK_WITH_VTK "Build the VTK adapter and the frenetkit CLI" ON)
option(FK_WITH_PARAVIEW "Build the ParaView plugin FrenetKit where ParaView's development files are found" ON)
option(BUILD_SHARED_LIBS "Build shared libraries (default: static)" OFF)

set(FK_WARNINGS -Wall -Wextra -Wpedantic -Wfloat-conversion -Wshadow)
if(FK_WERROR)
  list(APPEND FK_WARNINGS -Werror)
endif()
# Kept in variables: tests/consumer builds programs against the installed
# library and must compile and link them with the same sanitizer runtime.
set(FK_SANITIZE_COMPILE_FLAGS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
set(FK_SANITIZE_LINK_FLAGS -fsanitize=address,undefined)
if(FK_SANITIZE)
  add_compile_options(${FK_SANITIZE_COMPILE_FLAGS})
  add_link_options(${FK_SANITIZE_LINK_FLAGS})
endif()

include(GNUInstallDirs)
# Installed programs find our shared libraries (if BUILD_SHARED_LIBS) through
# $ORIGIN, and VTK/ParaView's through the link path they were built with.
if(NOT DEFINED CMAKE_INSTALL_RPATH)
  set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
endif()
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)

# Link-time optimisation: the small vector functions (vec3.c, quat.c) are
# inlined into the per-sample loop, ~1.3x faster (README, Performance). Off
# under the sanitizers, which want the functions as they are.
include(CheckIPOSupported)
check_ipo_supported(RESULT FK_IPO LANGUAGES C)
if(FK_IPO AND NOT FK_SANITIZE AND NOT CMAKE_BUILD_TYPE STREQUAL "Debug")
  set(CMAKE_INTERPROCEDURAL_OPTIMIZATION ON)
endif()

# ---- core: C11 + libm only -------------------------------------------------
# The frames, bars and rotation curves (src/core), the chapter's own
# mathematics (src/chapter: four squares, SU(2), SO(4), the matrix
# exponential) and the catalog's curves (curves/space, curves/rotation).
file(GLOB FK_CORE_SOURCES CONFIGURE_DEPENDS src/core/*.c src/chapter/*.c curves/space/*.c
     curves/rotation/*.c)
add_library(frenetkit ${FK_CORE_SOURCES})
add_library(frenetkit::frenetkit ALIAS frenetkit)
target_include_directories(frenetkit PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_options(frenetkit PRIVATE ${FK_WARNINGS})
target_link_libraries(frenetkit PUBLIC m)
# With LTO, keep ordinary object code in the archive too, so programs built
# without LTO (or by another compiler) can link the installed library.
if(CMAKE_INTERPROCEDURAL_OPTIMIZATION AND CMAKE_C_COMPILER_ID STREQUAL "GNU")
  target_compile_options(frenetkit PRIVATE -ffat-lto-objects)
endif()
# PIC even when static, so the archive can go into a shared object (the VTK
# adapter, a ParaView plugin, a Python extension).
set_target_properties(frenetkit PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  VERSION ${PROJECT_VERSION}
  SOVERSION ${PROJECT_VERSION_MAJOR})

# ---- VTK adapter and CLI ---------------------------------------------------
if(FK_WITH_VTK)
  enable_language(CXX)
  add_subdirectory(src/io)
  add_subdirectory(src/vtk)
  add_subdirectory(src/expr)
  add_subdirectory(src/geo)
  add_subdirectory(src/chapter/claims)
  add_subdirectory(src/cli)
  # The geodesic, rhumb and aircraft commands use the GeographicLib adapter.
  target_link_libraries(frenetkit_cli PRIVATE frenetkit_geo)
  add_subdirectory(bench)
  # Not under the sanitizers: pvbatch, which loads the plugin, is not
  # instrumented, and an instrumented plugin cannot be loaded into it.
  if(FK_WITH_PARAVIEW AND NOT FK_SANITIZE)
    add_subdirectory(src/paraview)
  endif()
endif()

# ---- install and export ------------------------------------------------------
# find_package(frenetkit) gives frenetkit::frenetkit (the core, also through
# pkg-config frenetkit) and each adapter in its own export set, which the
# package config loads only where that adapter's C++ library is found, so
# users of the core never need VTK, muparser or GeographicLib.
set(FK_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/frenetkit)
install(TARGETS frenetkit EXPORT frenetkitTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/frenetkit DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  FILES_MATCHING PATTERN "*.h")
foreach(adapter io vtk expr geo)
  if(TARGET frenetkit_${adapter})
    install(TARGETS frenetkit_${adapter} EXPORT frenetkit_${adapter}Targets
      ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
      LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
    install(EXPORT frenetkit_${adapter}Targets NAMESPACE frenetkit:: DESTINATION ${FK_CMAKEDIR})
  endif()
endforeach()
if(TARGET frenetkit_cli)
  install(TARGETS frenetkit_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

install(EXPORT frenetkitTargets NAMESPACE frenetkit:: DESTINATION ${FK_CMAKEDIR})
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/frenetkitConfig.cmake.in
  ${PROJECT_BINARY_DIR}/frenetkitConfig.cmake INSTALL_DESTINATION ${FK_CMAKEDIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/frenetkitConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/frenetkitConfig.cmake
  ${PROJECT_BINARY_DIR}/frenetkitConfigVersion.cmake DESTINATION ${FK_CMAKEDIR})

# frenetkit.pc is relocatable: prefix is found from the .pc file's own place,
# so `cmake --install --prefix X` (tests/consumer does this) gives a working
# file for X. Absolute LIBDIR/INCLUDEDIR are used as they are.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(FK_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
  file(RELATIVE_PATH FK_PC_UP /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
  string(REGEX REPLACE "/$" "" FK_PC_UP "${FK_PC_UP}")
  set(FK_PC_PREFIX "\${pcfiledir}/${FK_PC_UP}")
endif()
foreach(d LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${d}}")
    set(FK_PC_${d} "${CMAKE_INSTALL_${d}}")
  else()
    set(FK_PC_${d} "\${prefix}/${CMAKE_INSTALL_${d}}")
  endif()
endforeach()
configure_file(cmake/frenetkit.pc.in ${PROJECT_BINARY_DIR}/frenetkit.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/frenetkit.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# ---- tests (after every target they may refer to) ---------------------------
enable_testing()
add_subdirectory(tests)
