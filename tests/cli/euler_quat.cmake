# CLI tests of `frenetkit euler` and `frenetkit quat`, included from
# tests/cli/CMakeLists.txt (after FK_PYTHON3 is found there). Each group is
# a case_* function of test_euler_quat.py; values are checked against
# closed forms computed in Python.
foreach(group euler_usage euler_aircraft euler_decompose euler_gimbal_lock
              euler_bad_input quat_ops quat_bad_input)
  add_test(NAME cli.${group}
    COMMAND ${FK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_euler_quat.py
            $<TARGET_FILE:frenetkit_cli> ${group})
endforeach()
