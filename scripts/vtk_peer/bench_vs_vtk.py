#!/usr/bin/env python3
"""SXMPVO against VTK's approximate sort, in one run (issue 12; run by scripts/bench_vs_vtk).

    bench_vs_vtk.py VISORDER OUT_DIR [BENCH_TOPOLOGY]

For the issue's two meshes (the double helix at 1.0M tets and the slabs 50x50x100 with 50
gaps, 1.5M tets, rotated as in the paper's Fig. 13) and one perspective view at the chosen size
(1024x1024 by default), in the same run:

- VTK's vtkCellCenterDepthSort (scripts/vtk_peer/vtk_peer.py sort): the warm time, the median
  of the traversals after the first (the first also computes the cell centres), wall and CPU;
- `visorder sort --json` on one and on two threads, each a fresh process, BENCH_REPEATS times:
  the sort (phases I-IV) as the median of the runs, wall and process CPU, the topology, the
  face planes (set-up), read, and the whole process (wall, CPU, peak resident memory);
- with BENCH_TOPOLOGY (build/bench/bench_topology), the topology build from 105K to 6M cells
  (slabs 50 x 50 x nz), one and two threads, for linearity.

Prints a Markdown report and writes OUT_DIR/bench_vs_vtk.md and .json. Environment: BENCH_SIZE
(1024x1024), BENCH_REPEATS (5), BENCH_DIR (0.3,0.5,-0.8: the eye's direction from the centre,
as bench/scenes.h), BENCH_LINEARITY (1; 0 skips it).
"""
import json
import os
import resource
import statistics
import subprocess
import sys
import time

from peer_run import fmt, machine  # scripts/vtk_peer/peer_run.py, beside this script

HERE = os.path.dirname(os.path.abspath(__file__))

MESHES = [
    ("helix 1.0M", "helix1m", "helix", ["--cells", "1000000"]),
    ("slabs 50x50x100, 50 gaps", "slabs50g", "slabs",
     ["--nx", "50", "--ny", "50", "--nz", "100", "--gaps", "50", "--rx", "45", "--ry", "45"]),
]


def log(msg):
    print("bench_vs_vtk: " + msg, file=sys.stderr, flush=True)


def run_timed(cmd, ok=(0,)):
    """Runs cmd: its stdout, wall seconds and CPU seconds (user + system, from the resource usage
    of children, which grows by this child's alone)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode not in ok:
        sys.exit("bench_vs_vtk: %s failed (%d):\n%s" % (" ".join(cmd[:3]), p.returncode, p.stderr))
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return p.stdout, wall, cpu


def loadavg():
    try:
        return os.getloadavg()[0]
    except OSError:
        return -1.0


def med(values):
    return statistics.median(values) if values else None


class Bench:
    def __init__(self, visorder, out, size, repeats, direction):
        self.v, self.out, self.size, self.repeats, self.dir = visorder, out, size, repeats, direction
        os.makedirs(out, exist_ok=True)

    def gen(self, name, family, params):
        path = os.path.join(self.out, name + ".vtk")
        if not os.path.exists(path):
            log("generating " + path)
            run_timed([self.v, "gen", family, "--out", path] + params)
        return path

    def view(self, mesh, name):
        out, _, _ = run_timed([self.v, "view", mesh, "--dir", self.dir, "--size", self.size])
        path = os.path.join(self.out, name + ".view.json")
        open(path, "w").write(out)
        return path

    def vtk(self, mesh, view, name):
        order = os.path.join(self.out, name + ".vtk-order.txt")
        out, _, _ = run_timed([sys.executable, os.path.join(HERE, "vtk_peer.py"), "sort", mesh, view,
                                  order, "--repeats", str(self.repeats + 1)])
        return json.loads(out)

    def ours(self, mesh, view, threads):
        """Medians over fresh `visorder sort` processes; the peak RSS is the largest."""
        runs = []
        for _ in range(self.repeats):
            out, wall, cpu = run_timed([self.v, "sort", mesh, "--view", view, "--threads", str(threads),
                                           "--allow-cycles", "--json"])
            runs.append((json.loads(out), wall, cpu))
        rss = self.peak_rss(mesh, view, threads)
        j = runs[0][0]
        st = lambda key: med([r[0]["stats"]["times_s"][key] for r in runs])  # noqa: E731
        top = lambda key: med([r[0]["times_s"][key] for r in runs])  # noqa: E731
        cpu = lambda key: med([r[0]["cpu_times_s"][key] for r in runs])  # noqa: E731
        first = [r[0]["times_s"]["read"] + r[0]["times_s"]["topology"] + r[0]["times_s"]["setup"] +
                 r[0]["stats"]["times_s"]["total"] for r in runs]
        return {"threads": threads, "n": j["stats"]["n"], "b": j["stats"]["b"], "a": j["stats"]["a"],
                "cyclic": j["cyclic"], "sort_s": st("total"), "sort_cpu_s": cpu("sort"),
                "phases_s": {k: st(k) for k in ("arrows", "exterior", "abuffer", "dfs", "cycles")},
                "read_s": top("read"), "read_cpu_s": cpu("read"), "topology_s": top("topology"),
                "topology_cpu_s": cpu("topology"), "setup_s": top("setup"), "setup_cpu_s": cpu("setup"),
                "first_sort_s": med(first), "process_wall_s": med([r[1] for r in runs]),
                "process_cpu_s": med([r[2] for r in runs]), "peak_bytes": j["stats"]["peak_bytes"],
                "peak_rss_bytes": rss}

    def peak_rss(self, mesh, view, threads):
        """The peak resident memory of one `visorder sort` process (GNU time's %M, KiB)."""
        timing = os.path.join(self.out, "rss.txt")
        cmd = ["/usr/bin/time", "-f", "%M", "-o", timing, self.v, "sort", mesh, "--view", view, "--threads",
               str(threads), "--allow-cycles", "--json"]
        if not os.path.exists("/usr/bin/time"):
            return None
        run_timed(cmd)
        return int(open(timing).read().split()[-1]) * 1024

    def case(self, label, name, family, params):
        mesh = self.gen(name, family, params)
        view = self.view(mesh, name)
        load0 = loadavg()
        log("%s: VTK vtkCellCenterDepthSort" % label)
        vtk_res = self.vtk(mesh, view, name)
        log("%s: visorder sort, 1 and 2 threads" % label)
        one, two = self.ours(mesh, view, 1), self.ours(mesh, view, 2)
        return {"mesh": label, "file": mesh, "view": json.load(open(view)), "vtk": vtk_res, "one": one,
                "two": two, "load_start": load0, "load_end": loadavg()}


def linearity(bench_topology):
    """bench_topology's BM_TopologySlabs (105K .. 6M cells) as rows."""
    p = subprocess.run([bench_topology, "--benchmark_filter=BM_TopologySlabs", "--benchmark_format=json"],
                       capture_output=True, text=True)
    if p.returncode != 0:
        log("bench_topology failed: " + p.stderr[-300:])
        return []
    rows = []
    for b in json.loads(p.stdout)["benchmarks"]:
        rows.append({"name": b["name"], "cells": int(b["cells"]), "threads": int(b["threads"]),
                     "real_ms": b["real_time"], "cpu_ms": b["cpu_time"], "topo_MB": b["topo_MB"],
                     "mesh_MB": b["mesh_MB"]})
    return rows


def mib(b):
    return "-" if b is None else "%.0f" % (b / 2**20)


def report_md(cases, lin, meta):
    lines = ["## SXMPVO against VTK's vtkCellCenterDepthSort (issue 12)", "", meta, "",
             "| mesh | cells | VTK warm s (CPU) | visorder 1T s (CPU) | 1T / VTK | visorder 2T s (CPU) "
             "| 2T / VTK | 1T / 2T |",
             "|---|---|---|---|---|---|---|---|"]
    for c in cases:
        v, one, two = c["vtk"], c["one"], c["two"]
        lines.append("| %s | %s | %s (%s) | %s (%s) | %.2fx | %s (%s) | %.2fx | %.2fx |" % (
            c["mesh"], fmt(one["n"]), fmt(v["warm_s"]), fmt(v["warm_cpu_s"]), fmt(one["sort_s"]),
            fmt(one["sort_cpu_s"]), one["sort_s"] / v["warm_s"], fmt(two["sort_s"]), fmt(two["sort_cpu_s"]),
            two["sort_s"] / v["warm_s"], one["sort_s"] / two["sort_s"]))
    lines += ["", "Phases of `visorder sort` (median wall seconds; topology and set-up with their process CPU "
              "seconds), the sorter's peak memory and the process's peak resident memory:", "",
              "| mesh | threads | read | topology (CPU) | set-up: planes (CPU) | I arrows | II exterior | "
              "III abuffer | IV dfs | read + topology + first sort | b | a | sorter peak MiB | RSS MiB |",
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for c in cases:
        for r in (c["one"], c["two"]):
            ph = r["phases_s"]
            lines.append("| %s | %d | %s | %s (%s) | %s (%s) | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                c["mesh"], r["threads"], fmt(r["read_s"]), fmt(r["topology_s"]), fmt(r["topology_cpu_s"]),
                fmt(r["setup_s"]), fmt(r["setup_cpu_s"]), fmt(ph["arrows"]), fmt(ph["exterior"]),
                fmt(ph["abuffer"]), fmt(ph["dfs"]), fmt(r["first_sort_s"]), fmt(r["b"]), fmt(r["a"]),
                mib(r["peak_bytes"]), mib(r["peak_rss_bytes"])))
    if lin:
        lines += ["", "Topology build (bench/topology_bench.cpp, slabs 50 x 50 x nz, 6 tets per hex, nz / 2 "
                  "gaps; wall and process CPU per build):", "",
                  "| cells | threads | wall ms | CPU ms | ns per cell (CPU) | topology MB | mesh MB |",
                  "|---|---|---|---|---|---|---|"]
        for r in lin:
            lines.append("| %s | %d | %.0f | %.0f | %.0f | %.0f | %.0f |" % (
                fmt(r["cells"]), r["threads"], r["real_ms"], r["cpu_ms"], 1e6 * r["cpu_ms"] / r["cells"],
                r["topo_MB"], r["mesh_MB"]))
    return "\n".join(lines) + "\n"


def main(argv):
    visorder, out = argv[1], argv[2]
    bench_topology = argv[3] if len(argv) > 3 else ""
    size = os.environ.get("BENCH_SIZE", "1024x1024")
    repeats = int(os.environ.get("BENCH_REPEATS", "5"))
    direction = os.environ.get("BENCH_DIR", "0.3,0.5,-0.8")
    bench = Bench(visorder, out, size, repeats, direction)
    started = time.strftime("%Y-%m-%d %H:%M %Z")
    load0 = loadavg()
    cases = [bench.case(*m) for m in MESHES]
    lin = []
    if os.environ.get("BENCH_LINEARITY", "1") != "0" and bench_topology and os.path.exists(bench_topology):
        log("topology linearity (bench_topology)")
        lin = linearity(bench_topology)
    import vtk
    meta = ("VTK %s from PyPI against `visorder sort` at %s, eye direction %s, %d runs each (VTK: warm "
            "median of %d traversals after the first), generated %s by scripts/bench_vs_vtk on %s; load "
            "average %.2f at the start, %.2f at the end (a shared machine: compare CPU beside wall). "
            "Ratios are wall time of the sort (visorder: phases I-IV) over VTK's warm wall time." % (
                vtk.vtkVersion.GetVTKVersion(), size, direction, repeats, repeats, started, machine(), load0,
                loadavg()))
    md = report_md(cases, lin, meta)
    open(os.path.join(out, "bench_vs_vtk.json"), "w").write(
        json.dumps({"cases": cases, "linearity": lin, "meta": meta}, indent=1))
    open(os.path.join(out, "bench_vs_vtk.md"), "w").write(md)
    print(md)
    log("wrote %s/bench_vs_vtk.md and bench_vs_vtk.json" % out)


if __name__ == "__main__":
    main(sys.argv)
