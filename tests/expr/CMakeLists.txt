# Tests of the formula curves (frenetkit_expr): test_expr_curve exits with
# its number of failures. It reads the example files in curves/examples and
# writes its scratch curve files into ${CMAKE_CURRENT_BINARY_DIR}.
add_executable(test_expr_curve test_expr_curve.c ${PROJECT_SOURCE_DIR}/tests/common/check.c)
target_include_directories(test_expr_curve PRIVATE ${PROJECT_SOURCE_DIR}/tests/common)
target_compile_options(test_expr_curve PRIVATE ${FK_WARNINGS})
target_link_libraries(test_expr_curve PRIVATE frenetkit::frenetkit_expr)
add_test(NAME expr.curve
  COMMAND test_expr_curve ${PROJECT_SOURCE_DIR}/curves/examples ${CMAKE_CURRENT_BINARY_DIR})
