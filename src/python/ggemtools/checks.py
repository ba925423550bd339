"""Assertions of the case tests: each prints what it compared, and the test
exits non-zero if any failed."""

import csv
import sys

_failures = []


def read_csv(path):
    """Columns of a CSV file (header row) as lists of floats (or strings)."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    header, data = rows[0], rows[1:]
    cols = {}
    for j, name in enumerate(header):
        vals = []
        for r in data:
            try:
                vals.append(float(r[j]))
            except (ValueError, IndexError):
                vals.append(r[j] if j < len(r) else "")
        cols[name.strip()] = vals
    return cols


def expect(ok, message):
    """Record one check."""
    print("%s  %s" % ("ok  " if ok else "FAIL", message))
    if not ok:
        _failures.append(message)
    return ok


def expect_between(value, lo, hi, what):
    return expect(lo <= value <= hi, "%s = %.6g in [%.6g, %.6g]" % (what, value, lo, hi))


def expect_below(value, limit, what):
    return expect(value < limit, "%s = %.6g < %.6g" % (what, value, limit))


def finish():
    """Exit 1 if any check failed."""
    if _failures:
        print("%d check(s) failed" % len(_failures))
        sys.exit(1)
    print("all checks passed")
    sys.exit(0)
