"""Helpers of the convergence studies: case times, cell centres, order tables."""

import csv
import math
import os

from . import foam


def latest_time(case):
    """Name of the latest time directory of a case (excluding 0)."""
    times = []
    for name in os.listdir(case):
        try:
            times.append((float(name), name))
        except ValueError:
            pass
    if not times:
        raise RuntimeError("no time directories in %s" % case)
    return max(times)[1]


def cell_centres(case, time=None):
    """Cell centres written by 'postProcess -func writeCellCentres'."""
    time = time or latest_time(case)
    return foam.read_internal_field(os.path.join(case, time, "C"))


def observed_orders(h, e):
    """Observed order between successive (h, error) pairs; first is None."""
    orders = [None]
    for i in range(1, len(h)):
        if e[i] > 0 and e[i - 1] > 0:
            orders.append(math.log(e[i - 1] / e[i]) / math.log(h[i - 1] / h[i]))
        else:
            orders.append(float("nan"))
    return orders


def write_convergence(path, rows, columns, error_columns=("L2", "Linf")):
    """Write rows (one per mesh, h in column 'h') with the observed orders."""
    hcol = columns.index("h")
    table = [dict(zip(columns, r)) for r in rows]
    for name in error_columns:
        ecol = columns.index(name)
        orders = observed_orders([r[hcol] for r in rows], [r[ecol] for r in rows])
        for t, o in zip(table, orders):
            t["order_" + name] = "" if o is None else "%.4f" % o
    header = list(columns) + ["order_" + n for n in error_columns]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=header)
        w.writeheader()
        for t in table:
            w.writerow({k: (("%.6e" % v) if isinstance(v, float) else v)
                        for k, v in t.items()})
    print(",".join(header))
    for t in table:
        print(",".join(str(t[k]) for k in header))


def plot_convergence(path, rows, title, columns=("L2", "Linf"), all_columns=None):
    """Log-log plot of the errors against h with a slope-2 guide."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    all_columns = all_columns or ["n", "h", "L2", "Linf"]
    h = [r[1] for r in rows]
    fig, ax = plt.subplots(figsize=(5, 4))
    for i, name in enumerate(columns):
        ax.loglog(h, [r[2 + i] for r in rows], "o-", label=name)
    e0 = rows[0][2]
    ax.loglog(h, [e0 * (x / h[0])**2 for x in h], "k--", lw=0.8, label="slope 2")
    ax.set_xlabel("h")
    ax.set_ylabel("relative error")
    ax.set_title(title, fontsize=8)
    ax.legend()
    ax.grid(True, which="both", lw=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)
