"""The assertion helper the bridge's Python client tests share: one line per check, exit 1 on
the first failure."""
import sys

passed = 0


def check(cond, what):
    global passed
    if not cond:
        print("FAIL:", what)
        sys.exit(1)
    passed += 1
    print("ok:", what)
