#!/usr/bin/env python3
"""The peer comparison (run by run.sh inside its VTK virtual environment).

For every mesh and view: VTK's vtkCellCenterDepthSort timed and its order checked by
`visorder verify --order` (violations against the exact oracle, and the image error of our
renderer composited in VTK's order), next to `visorder bench` for our sorters on the same mesh
and view, and VTK's volume mappers timed offscreen where they can run. Writes OUT/report.md and
OUT/report.json.
"""
import json
import os
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
MAPPERS = ("zsweep", "raycast", "projected_tetrahedra")


def log(msg):
    print("vtk_peer: " + msg, file=sys.stderr, flush=True)


def run(cmd, timeout=None, check=True):
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return None, "timed out after %d s" % timeout
    if check and p.returncode != 0:
        sys.exit("vtk_peer: %s failed (%d):\n%s" % (" ".join(cmd[:3]), p.returncode, p.stderr))
    return p, p.stderr


def failure_reason(p, err):
    """Why a mapper subprocess failed: its exit status (a signal for a crash) and its last stderr
    line that is not VTK's warning about the missing X server (it falls back to EGL)."""
    import re
    if p is None:
        return err
    status = "killed by signal %d" % -p.returncode if p.returncode < 0 else "exit status %d" % p.returncode
    lines = [re.sub(r"\x1b\[[0-9;]*m", "", ln).strip() for ln in (err or "").splitlines()]
    lines = [ln for ln in lines if ln and "bad X server connection" not in ln]
    return (status + (": " + lines[-1] if lines else ""))[:200]


def loadavg():
    try:
        return os.getloadavg()[0]
    except OSError:
        return -1


class Peer:
    def __init__(self, visorder, out, size, repeats, mappers):
        self.v, self.out, self.size, self.repeats, self.mappers = visorder, out, size, repeats, mappers
        os.makedirs(out, exist_ok=True)

    def gen(self, name, family, params):
        path = os.path.join(self.out, name + ".vtk")
        if not os.path.exists(path):
            run([self.v, "gen", family, "--out", path] + params)
        return path

    def view(self, mesh, direction, tag):
        p, _ = run([self.v, "view", mesh, "--dir", direction, "--size", self.size])
        path = os.path.join(self.out, tag + ".view.json")
        open(path, "w").write(p.stdout)
        return path

    def vtk_sort(self, mesh, view, tag):
        order = os.path.join(self.out, tag + ".vtk-order.txt")
        p, _ = run([sys.executable, os.path.join(HERE, "vtk_peer.py"), "sort", mesh, view, order,
                    "--repeats", str(self.repeats)])
        return json.loads(p.stdout), order

    def verify(self, mesh, view, order, tag):
        p, _ = run([self.v, "verify", mesh, "--view", view, "--order", order, "--json",
                    "--images", os.path.join(self.out, tag + ".vtk-images")], check=False)
        if p.returncode not in (0, 1):
            sys.exit("vtk_peer: visorder verify failed (%d):\n%s" % (p.returncode, p.stderr))
        return json.loads(p.stdout)

    def ours(self, mesh, view):
        p, _ = run([self.v, "bench", mesh, "--view", view, "--integrators", "none", "--repeats",
                    str(self.repeats), "--json"])
        return json.loads(p.stdout)

    def mapper(self, name, mesh, view, tag):
        png = os.path.join(self.out, "%s.%s.png" % (tag, name))
        p, err = run([sys.executable, os.path.join(HERE, "vtk_peer.py"), "mapper", name, mesh, view, png],
                     timeout=600, check=False)
        if p is None or p.returncode != 0 or not p.stdout.strip():
            return {"mapper": name, "skipped": failure_reason(p, err)}
        return json.loads(p.stdout)

    def case(self, name, mesh, direction):
        tag = "%s.%s" % (name, direction.replace(",", "_"))
        view = self.view(mesh, direction, tag)
        log("%s: VTK sort" % tag)
        load0 = loadavg()
        vtk_res, order = self.vtk_sort(mesh, view, tag)
        log("%s: visorder verify --order (VTK's order)" % tag)
        check = self.verify(mesh, view, order, tag)
        log("%s: visorder bench" % tag)
        ours = self.ours(mesh, view)
        maps = [self.mapper(m, mesh, view, tag) for m in self.mappers]
        return {"name": name, "direction": direction, "view": json.load(open(view)), "vtk": vtk_res,
                "vtk_verify": check, "ours": ours, "mappers": maps, "load_start": load0, "load_end": loadavg()}


def machine():
    cpu = "an unknown CPU"
    try:
        cpu = next(ln.split(":", 1)[1].strip() for ln in open("/proc/cpuinfo") if ln.startswith("model name"))
    except (OSError, StopIteration):
        pass
    return "%s, %d hardware threads" % (cpu, os.cpu_count() or 0)


def fmt(v, digits=3):
    if v is None:
        return "-"
    if isinstance(v, int):
        return "{:,}".format(v)
    return "%.*g" % (digits, v)


def report_md(cases, meta):
    lines = ["# VTK peer comparison\n", meta + "\n",
             "| mesh | view | method | sort time (s) | violating pixels | max abs | RMSE | load |",
             "|---|---|---|---|---|---|---|---|"]
    for c in cases:
        err = c["vtk_verify"].get("image_error") or {}
        vt = c["vtk"]
        lines.append("| %s | %s | VTK vtkCellCenterDepthSort | %s (first %s) | %s | %s | %s | %.2f |" % (
            c["name"], c["direction"], fmt(vt["median_s"]), fmt(vt["first_s"]),
            fmt(int(c["vtk_verify"]["violations"]["violating_pixels"])), fmt(err.get("max_abs")),
            fmt(err.get("rmse")), c["load_start"]))
        for m in c["ours"]["methods"]:
            e = m["image_error"] or {}
            lines.append("| | | visorder %s | %s | %s | %s | %s | %.2f |" % (
                m["name"], fmt(m["time_s"]), fmt(m["violating_pixels"]), fmt(e.get("max_abs")),
                fmt(e.get("rmse")), c["ours"]["load_average"]["start"][0]))
    lines += ["", "## VTK volume mappers (offscreen, one frame)", "",
              "| mesh | view | mapper | second render (s) | first render (s) | note |", "|---|---|---|---|---|---|"]
    for c in cases:
        for m in c["mappers"]:
            if "skipped" in m:
                lines.append("| %s | %s | %s | - | - | skipped: %s |" % (c["name"], c["direction"], m["mapper"],
                                                                        m["skipped"].replace("|", "/")))
            else:
                lines.append("| %s | %s | %s | %s | %s | %s |" % (c["name"], c["direction"], m["mapper"],
                                                               fmt(m["second_s"]), fmt(m["first_s"]), m["window"]))
    return "\n".join(lines) + "\n"


def main(argv):
    visorder, out = argv[1], argv[2]
    size = os.environ.get("PEER_SIZE", "512x512")
    repeats = int(os.environ.get("PEER_REPEATS", "3"))
    mappers = [m for m in os.environ.get("PEER_MAPPERS", ",".join(MAPPERS)).split(",") if m]
    peer = Peer(visorder, out, size, repeats, mappers)
    meshes = [("helix100k", peer.gen("helix100k", "helix", ["--cells", "100000"])),
              ("slabs20x20x40-g4", peer.gen("slabs20x20x40-g4", "slabs", ["--nx", "20", "--ny", "20", "--nz", "40",
                                                                           "--gaps", "4", "--rx", "45", "--ry", "45"]))]
    spx = os.path.join(ROOT, "..", "shared", "data", "spx.inp")
    if os.path.exists(spx):
        meshes.append(("spx", spx))
    dirs = os.environ.get("PEER_DIRS", "0,1,0.3;-0.3,-0.5,0.8").split(";")
    started = time.strftime("%Y-%m-%d %H:%M %Z")
    cases = [peer.case(name, mesh, d) for name, mesh in meshes for d in dirs]
    import vtk
    meta = ("VTK %s from PyPI; %s views, %d repeats, generated %s by scripts/vtk_peer/run.sh on %s. "
            "Times are wall clock on a shared machine (load average: 1-minute value at the start)." % (
                vtk.vtkVersion.GetVTKVersion(), size, repeats, started, machine()))
    open(os.path.join(out, "report.json"), "w").write(json.dumps(cases, indent=1))
    open(os.path.join(out, "report.md"), "w").write(report_md(cases, meta))
    log("wrote %s/report.md and report.json" % out)


if __name__ == "__main__":
    main(sys.argv)
