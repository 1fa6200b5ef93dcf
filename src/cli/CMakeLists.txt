# The frenetkit command line: build/frenetkit.
file(GLOB FK_VERIFY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/verify/*.c)
add_executable(frenetkit_cli main.c args.c outset.c report.c curve_options.c
  rotation_files.c rmf_arrays.c cmd_list.c cmd_analyze.c cmd_rotation_curve.c cmd_surface.c
  cmd_euler.c cmd_quat.c cmd_verify.c ${FK_VERIFY_SOURCES})
set_target_properties(frenetkit_cli PROPERTIES
  OUTPUT_NAME frenetkit
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(frenetkit_cli PRIVATE FK_VERSION="${PROJECT_VERSION}")
target_compile_options(frenetkit_cli PRIVATE ${FK_WARNINGS})
target_link_libraries(frenetkit_cli PRIVATE frenetkit frenetkit_vtk frenetkit_expr)
