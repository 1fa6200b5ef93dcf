#!/usr/bin/python3
"""valgrind_run.py -- run a command under valgrind and pass only if the
command's own exit status is the expected one AND valgrind reported
nothing.

usage: valgrind_run.py STATUS VALGRIND [VALGRIND-OPTIONS...] -- PROGRAM [ARGS...]

The valgrind options must include --error-exitcode=99 and -q (the CMake
callers pass them): then valgrind replaces the exit status by 99 when it
finds an error (an invalid access, an uninitialised read, a definite leak),
and prints nothing at all on a clean run. So the verdict is:
  - status != STATUS                        -> fail (99: valgrind found errors)
  - any valgrind line "==PID== ..." on stderr -> fail (a report that did not
    count as an error, e.g. a possible leak, is still a report)
  - otherwise                               -> pass.
Why not CTest's WILL_FAIL for the runs that must exit non-zero: WILL_FAIL
inverts the whole verdict, including a FAIL_REGULAR_EXPRESSION match, so an
exit 99 with "==123== Invalid read" was reported Passed. Here the expected
status is compared exactly and the report lines are looked for directly.
Exit status: 0 pass, 1 fail (the reason on stderr), 2 usage error.
"""
import re
import subprocess
import sys

VALGRIND_ERROR_STATUS = 99  # --error-exitcode given by the callers
REPORT_LINE = re.compile(r"^==\d+== ", re.MULTILINE)


def verdict(status, cmd):
    """(ok, reason) for running cmd and expecting exit status `status`."""
    if "--error-exitcode=%d" % VALGRIND_ERROR_STATUS not in cmd or "-q" not in cmd:
        return False, "the valgrind command lacks --error-exitcode=99 or -q"
    if status == VALGRIND_ERROR_STATUS:
        return False, "expected status 99 cannot be told from valgrind's own"
    p = subprocess.run(cmd, capture_output=True, text=True)
    report = REPORT_LINE.findall(p.stderr)
    reasons = []
    if p.returncode == VALGRIND_ERROR_STATUS:
        reasons.append("valgrind found errors (exit 99)")
    elif p.returncode != status:
        reasons.append(f"exit status {p.returncode}, want {status}")
    if report:
        lines = [l for l in p.stderr.splitlines() if REPORT_LINE.match(l)]
        reasons.append(f"{len(lines)} valgrind report line(s), first: {lines[0]!r}")
    if reasons:
        return False, "; ".join(reasons) + "\n--- stderr ---\n" + p.stderr[-4000:]
    return True, ""


def main(argv):
    if len(argv) < 4 or "--" not in argv:
        print(__doc__.split("\n\n")[1], file=sys.stderr)
        return 2
    try:
        status = int(argv[1])
    except ValueError:
        print(f"valgrind_run.py: STATUS '{argv[1]}' is not a number", file=sys.stderr)
        return 2
    sep = argv.index("--")
    cmd = argv[2:sep] + argv[sep + 1:]
    ok, reason = verdict(status, cmd)
    if not ok:
        print("FAIL:", reason, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
