# `frenetkit verify` (tests/cli/test_verify.py): included from
# tests/cli/CMakeLists.txt after FK_PYTHON3 is found. Every claim of
# chapter 23 must pass; --json, --only, --seed, --trials and the usage
# errors are pinned.
foreach(group all_pass json only seed usage)
  add_test(NAME cli.verify_${group}
    COMMAND ${FK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_verify.py
            $<TARGET_FILE:frenetkit_cli> ${group})
endforeach()
