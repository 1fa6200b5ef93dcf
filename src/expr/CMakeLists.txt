# frenetkit_expr: curves given by formulas (frenetkit/expr/expr_curve.h), parsed
# and evaluated by muparser through its C API (muParserDLL.h; Debian:
# libmuparser-dev). The only target that touches muparser; it is linked
# PRIVATELY, so users of the C header need no muparser headers or flags.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MUPARSER REQUIRED IMPORTED_TARGET muparser)
message(STATUS "frenetkit: muparser ${MUPARSER_VERSION}")

add_library(frenetkit_expr expr_curve.c)
add_library(frenetkit::frenetkit_expr ALIAS frenetkit_expr)
set_target_properties(frenetkit_expr PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(frenetkit_expr PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_options(frenetkit_expr PRIVATE ${FK_WARNINGS})
target_link_libraries(frenetkit_expr PUBLIC frenetkit)
target_link_libraries(frenetkit_expr PRIVATE PkgConfig::MUPARSER)
# mtx_t / call_once (C11 <threads.h>): in glibc's libc since 2.34, in
# libpthread before; Threads::Threads covers both.
set(THREADS_PREFER_PTHREAD_FLAG ON)
find_package(Threads REQUIRED)
target_link_libraries(frenetkit_expr PRIVATE Threads::Threads)
