"""Benchmark runs of the tutorials: one variant of a scene per case folder.

A variant is a tutorial with settings appended to system/parameters.override
(and optionally entries set in other dictionaries); each runs Allrun.pre and
the solver once, timed, and leaves a 'benchmark.json' with its wall time and
settings, so that an interrupted study resumes where it stopped and a study
run twice reuses what it has, as long as neither the tutorial's inputs nor
the build (the solver and the project's libraries) changed.
"""

import hashlib
import json
import os
import re
import shutil
import subprocess
import time

import numpy as np

from ggemtools import capsules, project_dir

PARTS = ("membrane", "local", "spreading", "wall", "interpolation", "global solve", "output",
         "checks", "contrast", "move")


def leading_options(args, options):
    """({name: value}, the rest) of a benchmark's command line: the leading
    '-name value' pairs for the names of options ({name: (type, default)}),
    in any order, then the positional arguments.  A missing or malformed
    value, or an option not in options, exits with a message naming it."""
    import sys
    values = {name: default for name, (_, default) in options.items()}
    args = list(args)
    while args and args[0].startswith("-"):
        name = args[0]
        if name not in options:
            sys.exit("unknown option %s (options: %s)" % (name, " ".join(sorted(options))))
        try:
            values[name] = options[name][0](args[1])
        except (IndexError, ValueError):
            sys.exit("option %s needs a %s value" % (name, options[name][0].__name__))
        args = args[2:]
    return values, args


def project():
    return project_dir()


def solver_env():
    env = dict(os.environ)
    env.setdefault("OMPI_MCA_btl_vader_single_copy_mechanism", "none")
    return env


def tutorial_digest(tutorial):
    """SHA-1 of the tutorial's inputs (0.orig, constant, system, Allrun.pre)
    without comments and blank space: part of a variant's key, so that a
    changed default re-runs the variants built on it (and a changed comment
    does not)."""
    src = os.path.join(project(), "tutorials", tutorial)
    h = hashlib.sha1()
    for item in ("0.orig", "constant", "system", "Allrun.pre"):
        p = os.path.join(src, item)
        files = [p] if os.path.isfile(p) else sorted(
            os.path.join(d, f) for d, _, fs in os.walk(p) for f in fs)
        for f in files:
            with open(f, errors="replace") as fh:
                text = fh.read()
            if item != "Allrun.pre":
                text = re.sub(r"/\*.*?\*/", "", re.sub(r"//[^\n]*", "", text), flags=re.S)
            h.update(os.path.relpath(f, src).encode())
            h.update(" ".join(text.split()).encode())
    return h.hexdigest()


_build_digest = {}


def build_digest():
    """SHA-1 of the project's solver, utilities and libraries as built
    (platforms/$WM_OPTIONS, the unit tests' binary aside): part of a variant's key, so that a rebuilt
    code re-runs the variants instead of reporting the numbers of the build
    before (empty where nothing is built)."""
    root = os.path.join(project(), "platforms", os.environ.get("WM_OPTIONS", ""))
    if root not in _build_digest:
        h = hashlib.sha1()
        for sub in ("bin", "lib"):
            d = os.path.join(root, sub)
            for f in sorted(os.listdir(d)) if os.path.isdir(d) else []:
                path = os.path.join(d, f)
                if os.path.isfile(path) and f != "ggemUnitTests":
                    h.update(f.encode())
                    with open(path, "rb") as fh:
                        for chunk in iter(lambda: fh.read(1 << 20), b""):
                            h.update(chunk)
        _build_digest[root] = h.hexdigest()
    return _build_digest[root]


def variant_key(tutorial, settings, dict_entries=(), np_ranks=1):
    """What a variant's record must match to be reused: the tutorial's
    inputs, the build, the settings and the number of ranks."""
    return {"tutorial": tutorial, "inputs": tutorial_digest(tutorial), "build": build_digest(),
            "settings": settings, "dict_entries": [list(e) for e in dict_entries],
            "np": np_ranks}


def cached_record(case, key):
    """The record of benchmark.json in case if it was made with key, else None."""
    path = os.path.join(case, "benchmark.json")
    if not os.path.exists(path):
        return None
    with open(path) as f:
        rec = json.load(f)
    return rec if rec.get("key") == key else None


def run_variant(tutorial, case, settings, dict_entries=(), np_ranks=1, force=False,
                timeout=None, application="ggemCapsuleFoam"):
    """Run <tutorial> in <case> with <settings> (text of parameters.override).

    dict_entries: (file, entry, value) set with foamDictionary after the copy.
    Returns the record of benchmark.json: settings, seconds (wall time of the
    solver), rc, maxRSS (kB, of the solver), and the case path.
    """
    record_path = os.path.join(case, "benchmark.json")
    key = variant_key(tutorial, settings, dict_entries, np_ranks)
    if not force:
        rec = cached_record(case, key)
        if rec is not None:
            return rec
    if os.path.exists(case):
        shutil.rmtree(case)
    src = os.path.join(project(), "tutorials", tutorial)
    os.makedirs(case)
    for item in ("0.orig", "constant", "system", "Allrun.pre"):
        p = os.path.join(src, item)
        (shutil.copytree if os.path.isdir(p) else shutil.copy2)(p, os.path.join(case, item))
    with open(os.path.join(case, "system", "parameters.override"), "w") as f:
        f.write(settings + "\n")
    env = solver_env()
    for file, entry, value in dict_entries:
        subprocess.run(["foamDictionary", "-entry", entry, "-set", str(value),
                        os.path.join(case, file)], check=True, env=env,
                       stdout=subprocess.DEVNULL)
    with open(os.path.join(case, "log.Allrun.pre"), "w") as log:
        subprocess.run(["./Allrun.pre"], cwd=case, check=True, env=env, stdout=log,
                       stderr=subprocess.STDOUT)
    cmd = [application]
    if np_ranks > 1:
        with open(os.path.join(case, "log.decomposePar"), "w") as log:
            subprocess.run(["decomposePar", "-force"], cwd=case, check=True, env=env,
                           stdout=log, stderr=subprocess.STDOUT)
        cmd = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(np_ranks),
               application, "-parallel"]
    start = time.time()
    memory = []             # (seconds, resident kB) of the solver, sampled
    rc = None
    with open(os.path.join(case, "log." + application), "w") as log:
        proc = subprocess.Popen(cmd, cwd=case, env=env, stdout=log, stderr=subprocess.STDOUT)
        while rc is None:
            try:
                rc = proc.wait(timeout=1.0)
            except subprocess.TimeoutExpired:
                memory.append((time.time() - start, resident_kB(proc.pid)))
                if timeout and time.time() - start > timeout:
                    proc.kill()
                    proc.wait()
                    rc = "timeout"
    seconds = time.time() - start
    rec = {"key": key, "case": case, "seconds": seconds, "rc": rc,
           "memory_kB": memory[::max(1, len(memory) // 200)]}
    with open(record_path, "w") as f:
        json.dump(rec, f, indent=1)
    return rec


def resident_kB(pid):
    """Resident memory of a process and its children (mpirun's ranks), kB."""
    total = 0
    pids = [pid]
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                if int(open("/proc/%s/stat" % entry).read().rsplit(")", 1)[1].split()[1]) == pid:
                    pids.append(int(entry))
            except (OSError, IndexError, ValueError):
                pass
    for p in pids:
        try:
            for line in open("/proc/%d/status" % p):
                if line.startswith("VmRSS:"):
                    total += int(line.split()[1])
        except OSError:
            pass
    return total


def profile(case, application="ggemCapsuleFoam", skip=2, slowest=False):
    """Mean ms per step of each part and of the SIMPLEC iterations.

    The first 'skip' steps (the solve from rest) are left out.  slowest:
    each part's time on the slowest rank (parallel logs), not the master's.
    """
    log = open(os.path.join(case, "log." + application)).read()
    rows = []
    line = (r"Capsules: ms per part on the slowest rank: (.*)" if slowest
            else r"Capsules: ms per part: (.*)")
    for m in re.finditer(line, log):
        parts = dict((k.strip(), float(v)) for k, v in
                     re.findall(r"([a-z ]+?) ([0-9.eE+-]+)(?:,|$)", m.group(1)))
        rows.append(parts)
    its = [int(x) for x in re.findall(r"^SIMPLE: (\d+) iterations", log, re.M)]
    out = {"steps": len(rows)}
    rows = rows[skip:] if len(rows) > skip else rows
    for p in PARTS:
        vals = [r.get(p, 0.0) for r in rows]
        out[p] = float(np.mean(vals)) if vals else float("nan")
    its = its[skip:] if len(its) > skip else its
    out["simpleIterations"] = float(np.mean(its)) if its else 0.0
    # (the wall correction is computed inside the global solve, which
    # evaluates the boundary condition: its time is in both)
    out["total"] = sum(out[p] for p in PARTS if p != "wall")
    # the solver's wall clock of the whole step (logs from before it was
    # printed: the sum of the parts)
    steps = [r["step"] for r in rows if "step" in r]
    out["step"] = float(np.mean(steps)) if steps else out["total"]
    return out


def run_end(case, application="ggemCapsuleFoam"):
    """(the last time the solver's log reached, whether it ended normally).

    A time series' last row is the state the last step started from, so the
    end of a run is read from its log."""
    log = open(os.path.join(case, "log." + application)).read()
    times = re.findall(r"^Time = (\S+)", log, re.M)
    return (float(times[-1]) if times else 0.0), bool(re.search(r"^End\s*$", log, re.M))


def series(case, capsule="capsule0"):
    return capsules.read_series(case, capsule)


def loglog_front(path, rows, x, y, label, title, xlabel, ylabel, highlight=None):
    """Log-log plot of y against x for the rows, labelled, with the Pareto front."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    pts = [(r[x], r[y], r[label]) for r in rows
           if np.isfinite(r.get(x, np.nan)) and np.isfinite(r.get(y, np.nan)) and r[y] > 0]
    fig, ax = plt.subplots(figsize=(7, 5))
    for xv, yv, lab in pts:
        style = "r*" if lab == highlight else "bo"
        ax.loglog(xv, yv, style, ms=10 if lab == highlight else 5)
        ax.annotate(lab, (xv, yv), fontsize=6, xytext=(3, 3), textcoords="offset points")
    front = pareto_front([(p[0], p[1]) for p in pts])
    if front:
        ax.loglog([p[0] for p in front], [p[1] for p in front], "g-", lw=1, label="Pareto front")
        ax.legend(fontsize=7)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title, fontsize=8)
    ax.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
    plt.close(fig)


def pareto_front(points):
    """The points not dominated in (cost, error), sorted by cost."""
    front = []
    for c, e in sorted(points):
        if not front or e < front[-1][1]:
            front.append((c, e))
    return front


def on_front(rows, x, y, name, label="variant"):
    pts = [(r[x], r[y]) for r in rows if np.isfinite(r.get(y, np.nan)) and r[y] > 0]
    me = [(r[x], r[y]) for r in rows if r[label] == name]
    if not me:
        return False
    c, e = me[0]
    return not any(cc <= c and ee < e for cc, ee in pts if (cc, ee) != (c, e))
