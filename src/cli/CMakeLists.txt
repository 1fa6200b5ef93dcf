# The frenetkit command line: build/frenetkit.
add_executable(frenetkit_cli main.c args.c outset.c report.c curve_options.c cmd_list.c
  cmd_analyze.c)
set_target_properties(frenetkit_cli PROPERTIES
  OUTPUT_NAME frenetkit
  RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_compile_definitions(frenetkit_cli PRIVATE FK_VERSION="${PROJECT_VERSION}")
target_compile_options(frenetkit_cli PRIVATE ${FK_WARNINGS})
target_link_libraries(frenetkit_cli PRIVATE frenetkit frenetkit_vtk)
