"""Read and write OpenFOAM ASCII field files (the subset the cases use)."""

import os
import re
import subprocess

import numpy as np

_NUMBER = r"[-+0-9.eE]+"


def _strip_comments(text):
    text = re.sub(r"/\*.*?\*/", "", text, flags=re.S)
    return re.sub(r"//[^\n]*", "", text)


def _parse_list(body, n, ncomp):
    """Parse n values (scalars or ncomp-tuples) from the start of body."""
    numbers = re.findall(_NUMBER, body.replace("(", " ").replace(")", " "),
                         flags=0)
    values = np.array(numbers[: n * ncomp], dtype=float)
    if values.size != n * ncomp:
        raise ValueError("list too short: %d of %d values" % (values.size, n * ncomp))
    return values.reshape(n, ncomp) if ncomp > 1 else values


def _read_entry(text, keyword, ncells=None):
    """Values of a 'keyword uniform X;' or 'keyword nonuniform List<T> n (...)'."""
    m = re.search(r"\b%s\s+(uniform|nonuniform)\s+" % re.escape(keyword), text)
    if not m:
        raise ValueError("no %s entry" % keyword)
    rest = text[m.end():]
    if m.group(1) == "uniform":
        if rest.lstrip().startswith("("):
            vals = np.array(re.findall(_NUMBER, rest[: rest.index(")")]), dtype=float)
        else:
            vals = np.array([float(re.match(r"\s*(%s)" % _NUMBER, rest).group(1))])
        if ncells is None:
            return vals if vals.size > 1 else vals[0]
        return np.tile(vals, (ncells, 1)) if vals.size > 1 else np.full(ncells, vals[0])
    lm = re.match(r"\s*List<(\w+)>\s*(\d+)\s*\(", rest)
    if not lm:
        raise ValueError("malformed nonuniform list for %s" % keyword)
    ncomp = {"scalar": 1, "vector": 3, "symmTensor": 6, "tensor": 9}[lm.group(1)]
    return _parse_list(rest[lm.end():], int(lm.group(2)), ncomp)


def read_internal_field(path, ncells=None):
    """internalField of an ASCII field file as an (n,) or (n, 3) array."""
    with open(path) as f:
        text = _strip_comments(f.read())
    return _read_entry(text, "internalField", ncells)


def read_patch_field(path, patch, n=None):
    """The 'value' entry of one patch of an ASCII field file."""
    with open(path) as f:
        text = _strip_comments(f.read())
    m = re.search(r"\b%s\s*\{" % re.escape(patch), text[text.index("boundaryField"):])
    if not m:
        raise ValueError("no patch %s in %s" % (patch, path))
    start = text.index("boundaryField") + m.end()
    depth, i = 1, start
    while depth:
        depth += {"{": 1, "}": -1}.get(text[i], 0)
        i += 1
    return _read_entry(text[start:i], "value", n)


def read_boundary(case):
    """[(name, type, nFaces, startFace)] from constant/polyMesh/boundary."""
    with open(os.path.join(case, "constant", "polyMesh", "boundary")) as f:
        text = _strip_comments(f.read())
    body = text[text.index("(", text.index("FoamFile") + 1 if "FoamFile" in text else 0):]
    patches = []
    for m in re.finditer(r"(\w+)\s*\{([^}]*)\}", body):
        d = dict(re.findall(r"(\w+)\s+([^;]+);", m.group(2)))
        patches.append((m.group(1), d.get("type"), int(d.get("nFaces", 0)),
                        int(d.get("startFace", 0))))
    return patches


_HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
  Written by ggemtools
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       %s;
    location    "%s";
    object      %s;
}
"""


def write_vol_field(case, time, name, values, dimensions):
    """Write a volScalarField or volVectorField with calculated patches."""
    values = np.asarray(values, dtype=float)
    vector = values.ndim == 2
    cls = "volVectorField" if vector else "volScalarField"
    zero = "(0 0 0)" if vector else "0"
    lines = [_HEADER % (cls, time, name), "dimensions      %s;\n" % dimensions]
    lines.append("internalField   nonuniform List<%s>\n%d\n(\n"
                 % ("vector" if vector else "scalar", len(values)))
    if vector:
        lines.extend("(%.17g %.17g %.17g)\n" % tuple(v) for v in values)
    else:
        lines.extend("%.17g\n" % v for v in values)
    lines.append(");\n\nboundaryField\n{\n")
    for pname, ptype, _, _ in read_boundary(case):
        if ptype in ("cyclic", "empty", "symmetryPlane", "symmetry", "wedge",
                     "processor", "cyclicAMI"):
            lines.append("    %s { type %s; }\n" % (pname, ptype))
        else:
            lines.append("    %s { type calculated; value uniform %s; }\n" % (pname, zero))
    lines.append("}\n")
    os.makedirs(os.path.join(case, time), exist_ok=True)
    with open(os.path.join(case, time, name), "w") as f:
        f.write("".join(lines))


def read_dict_values(path, keys):
    """Numeric 'key value;' entries of a dictionary file (top level only)."""
    with open(path) as f:
        text = _strip_comments(f.read())
    values = {}
    for key in keys:
        m = re.search(r"^\s*%s\s+(%s)\s*;" % (re.escape(key), _NUMBER), text, flags=re.M)
        if not m:
            raise ValueError("%s: no numeric entry %s" % (path, key))
        values[key] = float(m.group(1))
    return values


_expanded = {}


def _expanded_parameters(case):
    """system/parameters as OpenFOAM reads it (foamDictionary -expand: the
    includes, the overrides, #ifeq and #eval applied), one call per version
    of the file and of its overrides."""
    path = os.path.join(case, "system", "parameters")
    over = os.path.join(case, "system", "parameters.override")
    key = (os.path.abspath(path), os.path.getmtime(path),
           os.path.getmtime(over) if os.path.exists(over) else None)
    if key not in _expanded:
        out = subprocess.run(["foamDictionary", "-expand", path],
                             capture_output=True, text=True, check=True).stdout
        _expanded[key] = _strip_comments(out)
    return _expanded[key]


def _entry(case, name):
    """The value of a top-level entry of system/parameters (None: absent)."""
    m = re.search(r"^%s\s+([^;\n]+);" % re.escape(name), _expanded_parameters(case),
                  flags=re.M)
    return m.group(1).strip() if m else None


def word_parameter(case, name, default=None):
    """A word entry of a case's system/parameters as OpenFOAM reads it
    (default where the entry is absent; none given: an error)."""
    v = _entry(case, name)
    if v is None:
        if default is None:
            raise ValueError("%s/system/parameters: no entry %s" % (case, name))
        return default
    return v


def parameter(case, name, default=None):
    """A numeric entry of a case's system/parameters as OpenFOAM reads it
    (foamDictionary: #include, #sinclude "parameters.override" and #eval
    applied; default where the entry is absent, none given: an error)."""
    v = _entry(case, name)
    if v is None:
        if default is None:
            raise ValueError("%s/system/parameters: no entry %s" % (case, name))
        return default
    return float(v)
