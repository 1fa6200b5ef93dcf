# `frenetkit verify` (tests/cli/test_verify.py): included from
# tests/cli/CMakeLists.txt after FK_PYTHON3 is found. Every claim of
# chapter 23 must pass; --json, --only, --seed, --trials and the usage
# errors are pinned.
foreach(group all_pass json only seed usage)
  add_test(NAME cli.verify_${group}
    COMMAND ${FK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/test_verify.py
            $<TARGET_FILE:frenetkit_cli> ${group})
endforeach()
# The derivation of the accuracy `verify` demands of the library's
# derivatives (VACC_D12, VACC_D3 in src/chapter/claims/claims.h),
# re-measured: order-8 differences at any balanced step.
add_test(NAME cli.verify_accuracy_window
  COMMAND ${FK_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/order8_window.py)
