"""The end-to-end Python clients' checks: a line per check, and the exit
status from them (imported from beside the script)."""
import sys

_failures = 0


def check(name, ok, detail=""):
    global _failures
    print(("ok   " if ok else "FAIL ") + name + ("" if ok else ": " + str(detail)[:400]), flush=True)
    if not ok:
        _failures += 1


def finish():
    sys.exit(1 if _failures else 0)
