"""Capsule time series of ggemCapsuleFoam and the published reference curves."""

import collections
import csv
import os
import re

import numpy as np

from ggemtools import project_dir


from ggemtools.readers import read_series  # noqa: F401 (the reader lives there)


def case_settings(case, keys):
    """Values of keys from system/parameters, overridden by parameters.override."""
    out = {}
    for name in ("parameters", "parameters.override"):
        path = os.path.join(case, "system", name)
        if os.path.exists(path):
            text = re.sub(r"//[^\n]*", "", open(path).read())
            for key in keys:
                m = re.search(r"(?:^|[\s;])%s\s+([^;\s]+)\s*;" % key, text)
                if m and not m.group(1).startswith("#"):
                    out[key] = m.group(1)
    return out


def late_mean(t, y, span):
    """Mean of y over the last 'span' of t."""
    return float(np.mean(y[t >= t[-1] - span]))


def refdir():
    return os.path.join(project_dir(), "docs", "refdata")


def curves(filename, value_column, key_columns=("source",), filter_fn=None):
    """{key: (t, value)} of a digitised time-series file of docs/refdata."""
    cur = collections.defaultdict(list)
    for r in csv.DictReader(open(os.path.join(refdir(), filename))):
        if filter_fn and not filter_fn(r):
            continue
        key = tuple(r[k] for k in key_columns)
        key = key[0] if len(key) == 1 else key
        cur[key].append((float(r["t_gammadot"]), float(r[value_column])))
    out = {}
    for key, pts in cur.items():
        pts.sort()
        out[key] = (np.array([p[0] for p in pts]), np.array([p[1] for p in pts]))
    return out


def curve_deviation(t, y, tr, yr, tmin=0.5):
    """rms relative difference of y(t) from the curve (tr, yr), common times."""
    sel = (tr >= tmin) & (tr <= t[-1])
    if sel.sum() < 3:
        return float("nan")
    yi = np.interp(tr[sel], t, y)
    return float(np.sqrt(np.mean(((yi - yr[sel]) / yr[sel])**2)))


def write_rows(path, rows):
    """Write a list of dicts as CSV (the union of their keys) and print it."""
    keys = []
    for r in rows:
        keys += [k for k in r if k not in keys]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        for r in rows:
            w.writerow({k: ("%.6g" % v if isinstance(v, float) else v) for k, v in r.items()})
    print(open(path).read())
