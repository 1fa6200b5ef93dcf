# cmake -DBUILD_DIR=... -DPREFIX=... -DLIBDIR=... [-DCONFIG=...] -P install.cmake
# Installs the build tree into an empty PREFIX and checks what a consumer needs.
file(REMOVE_RECURSE "${PREFIX}")
set(config_args)
if(CONFIG)
  set(config_args --config "${CONFIG}")
endif()
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${PREFIX}" ${config_args}
  RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${rc})")
endif()
foreach(f include/frenetkit/types.h include/frenetkit/quat.h
          ${LIBDIR}/cmake/frenetkit/frenetkitConfig.cmake
          ${LIBDIR}/cmake/frenetkit/frenetkitConfigVersion.cmake
          ${LIBDIR}/cmake/frenetkit/frenetkitTargets.cmake
          ${LIBDIR}/pkgconfig/frenetkit.pc)
  if(NOT EXISTS "${PREFIX}/${f}")
    message(FATAL_ERROR "not installed: ${PREFIX}/${f}")
  endif()
endforeach()
