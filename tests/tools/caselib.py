"""What every cases script shares: report(ok, text) prints ok/FAIL and counts, finish() prints the
summary and exits with the status."""
import sys

failed = 0


def report(ok, text):
    global failed
    failed += not ok
    print(f"{'ok' if ok else 'FAIL'}: {text}")


def finish():
    print(f"{'FAILED' if failed else 'all passed'} ({failed} failures)")
    sys.exit(1 if failed else 0)
