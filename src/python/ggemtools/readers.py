"""Readers of what ggemCapsuleFoam writes, one per format.

- read_time_series: a capsule's time series, postProcessing/<fo>/<t>/<name>.dat
  (capsuleTimeSeries: '# Time ...' header line naming the columns);
- read_vtp: a membrane written for ParaView (membraneVTKWriter, ASCII VTK
  XML polydata);
- read_vtp_series: the ParaView '.series' (JSON) listing a capsule's .vtp;
- read_state: the restart state <time>/uniform/capsules (OpenFOAM ASCII).

OpenFOAM field files (U, p, ...) are read by ggemtools.foam.
"""

import json
import os
import re

import numpy as np

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def series_path(case, capsule="capsule0", start="0", name="capsules"):
    """Path of a capsule's time series in a case."""
    return os.path.join(case, "postProcessing", name, start, capsule + ".dat")


def read_time_series(path):
    """{column: array} of a capsule time series file."""
    header = None
    with open(path) as f:
        for line in f:
            if line.startswith("# Time"):
                header = line.split()[1:]
                break
    if header is None:
        raise ValueError("%s: no '# Time ...' header line" % path)
    data = np.atleast_2d(np.loadtxt(path, comments="#"))
    if data.size and data.shape[1] != len(header):
        raise ValueError("%s: %d columns in the rows, %d in the header"
                         % (path, data.shape[1], len(header)))
    return {name: data[:, i] for i, name in enumerate(header)}


def read_series(case, capsule="capsule0", start="0"):
    """The time series of one capsule of a case (columns as arrays)."""
    return read_time_series(series_path(case, capsule, start))


def read_vtp(path):
    """(points (n, 3), {name: array}) of an ASCII .vtp membrane: the point
    coordinates and every named point-data array, vectors as (n, 3)."""
    with open(path) as f:
        txt = f.read()
    arrays = []
    for m in re.finditer(r"<DataArray([^>]*)>(.*?)</DataArray>", txt, re.S):
        attrs = dict(re.findall(r'(\w+)="([^"]*)"', m.group(1)))
        if attrs.get("format", "ascii") != "ascii":
            raise ValueError("%s: only ASCII DataArrays are read" % path)
        values = np.array(m.group(2).split(), dtype=float)
        ncomp = int(attrs.get("NumberOfComponents", "1"))
        if ncomp > 1:
            values = values.reshape(-1, ncomp)
        arrays.append((m.start(), attrs.get("Name"), values))
    if "<Points>" not in txt:
        raise ValueError("%s: no <Points>" % path)
    pstart = txt.index("<Points>")
    ipoints = min((k for k, a in enumerate(arrays) if a[0] > pstart),
                  key=lambda k: arrays[k][0], default=None)
    if ipoints is None:
        raise ValueError("%s: no <Points> array" % path)
    data = {name: v for k, (pos, name, v) in enumerate(arrays) if name and k != ipoints}
    return arrays[ipoints][2].reshape(-1, 3), data


def read_vtp_series(path):
    """[(time, .vtp path)] of a ParaView .series file, in time order."""
    with open(path) as f:
        js = json.load(f)
    base = os.path.dirname(path)
    return sorted((float(f["time"]), os.path.join(base, f["name"])) for f in js["files"])


def read_state(path):
    """{capsule: {"N": int, "coefficients": array, ...}} of a restart state."""
    with open(path) as f:
        text = re.sub(r"/\*.*?\*/", "", f.read(), flags=re.S)
    text = re.sub(r"//[^\n]*", "", text)
    out = {}
    for m in re.finditer(r"(\w+)\s*\{", text):
        name = m.group(1)
        if name == "FoamFile":
            continue
        depth, i = 1, m.end()
        while depth and i < len(text):
            depth += {"{": 1, "}": -1}.get(text[i], 0)
            i += 1
        body = text[m.end():i - 1]
        nm = re.search(r"\bN\s+(\d+)\s*;", body)
        cm = re.search(r"\bcoefficients\s+(\d+)\s*\(", body)
        if not (nm and cm):
            continue
        n = int(cm.group(1))
        values = re.findall(_NUMBER, body[cm.end():])[:n]
        if len(values) != n:
            raise ValueError("%s: capsule %s has %d of %d coefficients"
                             % (path, name, len(values), n))
        entry = {"N": int(nm.group(1)), "coefficients": np.array(values, dtype=float)}
        for key in ("targetVolume", "volumeCorrected"):
            km = re.search(r"\b%s\s+(%s)\s*;" % (key, _NUMBER), body)
            if km:
                entry[key] = float(km.group(1))
        hv = re.search(r"\bhasVelocity0\s+(\w+)\s*;", body)
        entry["hasVelocity0"] = bool(hv) and hv.group(1) in ("true", "yes", "on", "1")
        out[name] = entry
    return out
