#!/usr/bin/python3
"""valgrind_selftest.py -- proves that the valgrind tests can fail: runs
valgrind_run.py, exactly as tests/cli/CMakeLists.txt does for the refused
`analyze line` (expected status 1), on valgrind_selftest_bad, a program that
exits 1 after one deliberate memory error. Each error must make
valgrind_run.py fail and name valgrind's finding; the error-free mode must
pass. The test itself expects these outcomes positively (no CTest
WILL_FAIL, which inverted the old valgrind_line test's verdict).

usage: valgrind_selftest.py VALGRIND BAD_PROGRAM
Exit status: the number of failures.
"""
import os
import subprocess
import sys

VALGRIND, BAD = sys.argv[1], sys.argv[2]
RUNNER = os.path.join(os.path.dirname(os.path.abspath(__file__)), "valgrind_run.py")
# The options of tests/cli/CMakeLists.txt's valgrind tests.
OPTIONS = ["--error-exitcode=99", "--leak-check=full", "--errors-for-leak-kinds=definite", "-q"]
# mode -> what valgrind must say (None: nothing, the runner must pass)
CASES = {"clean": None,
         "read": "Invalid read",
         "uninit": "uninitialised value",
         "leak": "definitely lost"}
failures = 0

for mode, finding in CASES.items():
    p = subprocess.run([sys.executable, RUNNER, "1", VALGRIND, *OPTIONS, "--", BAD, mode],
                       capture_output=True, text=True)
    if finding is None:
        ok = p.returncode == 0
        want = "pass (exit 0)"
    else:
        ok = p.returncode == 1 and "valgrind found errors (exit 99)" in p.stderr \
            and finding in p.stderr
        want = f"fail (exit 1) naming exit 99 and {finding!r}"
    print(f"{mode:7s}: valgrind_run.py exit {p.returncode}, want {want}: "
          f"{'ok' if ok else 'WRONG'}")
    if not ok:
        failures += 1
        print(p.stderr[-2000:], file=sys.stderr)

# A wrong expected status must fail too (the old WILL_FAIL test passed any
# non-zero status): the clean mode exits 1, so expecting 0 must fail.
p = subprocess.run([sys.executable, RUNNER, "0", VALGRIND, *OPTIONS, "--", BAD, "clean"],
                   capture_output=True, text=True)
ok = p.returncode == 1 and "exit status 1, want 0" in p.stderr
print(f"status : expecting 0 from an exit 1: valgrind_run.py exit {p.returncode}: "
      f"{'ok' if ok else 'WRONG'}")
failures += not ok
sys.exit(failures)
