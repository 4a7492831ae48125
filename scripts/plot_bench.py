#!/usr/bin/env python3
"""Error against time for `visorder bench`: one labelled point per method, log axes.

    scripts/plot_bench.py BENCH.csv OUT.png [--metric max_abs|rmse] [--title TEXT]

BENCH.csv is what `visorder bench --csv FILE` (or --out-dir DIR: DIR/bench.csv) writes. x is the
method's median time (sorters: the sort; integrators: the render with the SXMPVO order), y its
image error against the oracle's exact image. A method whose image is bit-identical to the
oracle's (error 0) cannot sit on a log axis: it is drawn on the floor line at the bottom,
marked "exact (0)". Sorters are circles, integrators squares.

matplotlib comes from the system python when present, otherwise from a virtual environment
under ~/.cache/visorder-venv that this script creates on first use (pip install matplotlib).
Optional: not part of scripts/test.
"""
import csv
import os
import subprocess
import sys

VENV = os.path.expanduser("~/.cache/visorder-venv")


def ensure_matplotlib():
    """Makes `import matplotlib` work: the system's, or the venv's (created on first use), whose
    site-packages joins sys.path (same interpreter, so no re-exec: callers keep their state)."""
    try:
        import matplotlib  # noqa: F401
        return
    except ImportError:
        pass
    py = os.path.join(VENV, "bin", "python")
    if not os.path.exists(py):
        print("plot_bench: creating %s with matplotlib (once)" % VENV, file=sys.stderr)
        subprocess.check_call([sys.executable, "-m", "venv", VENV])
    site = subprocess.check_output([py, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                                   text=True).strip()
    if not os.path.isdir(os.path.join(site, "matplotlib")):
        subprocess.check_call([py, "-m", "pip", "install", "--quiet", "matplotlib"])
    sys.path.insert(0, site)
    import matplotlib  # noqa: F401,F811


def read_rows(path, metric):
    rows = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            if not r.get(metric):
                continue  # no oracle: no error to plot
            rows.append({"kind": r["kind"], "method": r["method"], "time": float(r["time_s"]),
                         "error": float(r[metric]),
                         "violations": r.get("violating_pixels", "")})
    if not rows:
        sys.exit("plot_bench: %s has no rows with a %s value (was the oracle off?)" % (path, metric))
    return rows


def plot(rows, out, metric, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    nonzero = [r["error"] for r in rows if r["error"] > 0]
    floor = min(nonzero) / 10 if nonzero else 1e-8
    fig, ax = plt.subplots(figsize=(7.5, 5))
    for kind, marker, colour in (("sorter", "o", "tab:blue"), ("integrator", "s", "tab:orange")):
        pts = [r for r in rows if r["kind"] == kind]
        if not pts:
            continue
        ax.scatter([r["time"] for r in pts], [max(r["error"], floor) for r in pts], marker=marker,
                   color=colour, label=kind + "s", zorder=3)
        # In time order, a label goes above its point when the point is not lower than the
        # previous one, below otherwise; on the floor line labels alternate. Keeps neighbours
        # legible.
        prev = None
        for k, r in enumerate(sorted(pts, key=lambda p: p["time"])):
            above = k % 2 == 0 if r["error"] == 0 else (prev is None or r["error"] >= prev)
            prev = r["error"]
            text = r["method"]
            if r["error"] == 0:
                text += " (error 0)"
            if kind == "sorter" and r["violations"] not in ("", "0"):
                text += " [%s px]" % r["violations"]
            ax.annotate(text, (r["time"], max(r["error"], floor)), textcoords="offset points",
                        xytext=(5, 5 if above else -12), fontsize=8)
    ax.axhline(floor, color="grey", lw=0.8, ls="--", zorder=1)
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("median time (s): sort for sorters, render for integrators")
    ax.set_ylabel("image error vs oracle (%s)" % metric.replace("_", " "))
    ax.set_title(title or "visorder bench: error against time (dashed: bit-identical to the oracle)")
    ax.grid(True, which="both", lw=0.3)
    ax.legend(loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=120)
    print("wrote %s (%d methods)" % (out, len(rows)))


def main(argv):
    args = [a for a in argv[1:]]
    metric, title = "max_abs", ""
    if "--metric" in args:
        k = args.index("--metric")
        metric = args[k + 1]
        del args[k:k + 2]
    if "--title" in args:
        k = args.index("--title")
        title = args[k + 1]
        del args[k:k + 2]
    if len(args) != 2 or metric not in ("max_abs", "rmse"):
        sys.exit(__doc__)
    rows = read_rows(args[0], metric)
    ensure_matplotlib()
    plot(rows, args[1], metric, title)


if __name__ == "__main__":
    main(sys.argv)
