#!/usr/bin/python3
"""Time to solution: wallbench (dynamic boundary) against PySPH's own example dam_break_2d.

Usage (from anywhere; relative paths are relative to the repository root):
  /usr/bin/python3 bench/pysph_side_by_side.py [--bin build/bin/wallbench] [--repeats 3]
      [--dx 0.02] [--end 0.5] [--keep DIR]

The binary is --bin, else $WALLBENCH, else build/bin/wallbench. PySPH is Debian's python3-pysph
(`apt-get install -y python3-pysph`), run with /usr/bin/python3.

The case (checked against /usr/lib/python3/dist-packages/pysph/examples/dam_break_2d.py, PySPH
1.0~b1, and experiments/dam_break.json):
  * same physics: Wendland C2 kernel (PySPH WendlandQuintic = (1-q/2)^4 (2q+1), 7/(4 pi h^2)),
    h = 1.3 dx, alpha = 0.1, beta = 0, gamma = 7, rho0 = 1000, c0 = 10 sqrt(2 g H) with H = 2 m,
    4 m x 4 m tank, 1 m x 2 m column at the left wall.
  * PySPH's --dx does NOT rescale mass or smoothing length: the example sets m = rho0 * 0.03^2 and
    h = 1.3 * 0.03 as module constants for every dx (and its WCSPH scheme then resets the fluid's h
    from m/rho every step: UpdateSmoothingLengthFerrari). RescaledDamBreak2D below sets
    m = rho0 dx^2 and h = 1.3 dx for fluid and boundary after the example's create_particles.
  * Left as PySPH has them (they are PySPH's method, not ours): WCSPH with the PEC integrator,
    adaptive time step, Hughes-Graham EOS correction, 4 layers of boundary particles on and outside
    the walls, and its fluid block: get_2d_block places int(1/dx)+1 x int(2/dx)+1 particles from
    dx to 1+dx and dx to 2+dx (5151 particles at dx = 0.02, against wallbench's 5000 at cell
    centres), so PySPH's column holds 3 % more water.
  * One thread each: OMP_NUM_THREADS=1 for both, PySPH without --openmp, wallbench --threads 1.
    PySPH runs with --disable-output and -q (no files, no progress bar), wallbench with --no-vtk
    --quiet. Our fair-start settle stays ON (it is part of our procedure) and is reported apart.
  * Timings: wallbench main loop = summary.json wall_seconds; PySPH loop = the "Run took" time of
    its Application.solve (the solver's integration loop), read from its .info file as cpu_time
    (wall-clock despite the name; the same number it prints as "Run took: X secs" when not -q); "total" = the whole process wall time of each,
    measured here (includes PySPH's Python start-up, imports and the load of its compiled
    extension, and wallbench's set-up and settle). PySPH's step count is its Solver.count after the
    run, read in the child process that runs the subclass.
  * PySPH compiles its equations (Cython + C compiler) on first use and caches them under
    ~/.pysph: one untimed warm-up run of a few steps comes first so no timed run pays for it.
  * Runs alternate (wallbench, PySPH, wallbench, PySPH, ...) so that load on this shared machine
    hits both alike; medians over --repeats.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PYTHON = "/usr/bin/python3"  # Debian's, which has python3-pysph


def pysph_child(result_path, argv):
    """Run in a separate /usr/bin/python3 process: the example, rescaled, and what it did."""
    import pysph.examples.dam_break_2d as ex

    class RescaledDamBreak2D(ex.DamBreak2D):
        def create_particles(self):
            fluid, boundary = super().create_particles()
            # the example's m and h are those of dx = 0.03 whatever --dx says: rescale both arrays
            for pa in (fluid, boundary):
                pa.m[:] = ex.ro * self.dx ** 2
                pa.h[:] = self.hdx * self.dx
            self.n_fluid, self.n_boundary = fluid.get_number_of_particles(), boundary.get_number_of_particles()
            self.checked = {"m": float(fluid.m[0]), "h": float(fluid.h[0]), "hdx": self.hdx, "c0": self.co,
                            "alpha": ex.alpha, "beta": ex.beta, "gamma": ex.gamma, "rho0": ex.ro,
                            "x_range": [float(fluid.x.min()), float(fluid.x.max())],
                            "y_range": [float(fluid.y.min()), float(fluid.y.max())]}
            return [fluid, boundary]

    app = RescaledDamBreak2D(fname="dam_break_2d")
    t0 = time.time()
    app.run(argv=argv)  # setup (compile or load the cached extension) + solve; no post_process
    with open(app.info_filename) as f:
        info = json.load(f)
    res = {"steps": app.solver.count, "t_end": app.solver.t, "loop_seconds": info.get("cpu_time"),
           "completed": info.get("completed"), "run_seconds_in_process": time.time() - t0,
           "n_fluid": app.n_fluid, "n_boundary": app.n_boundary, "kernel": type(getattr(app.solver, "kernel", None)).__name__,
           "integrator": type(app.solver.integrator).__name__, "checked": app.checked}
    with open(result_path, "w") as f:
        json.dump(res, f)


def run_pysph(dx, end, work, max_steps=None):
    res_path = os.path.join(work, "pysph_result.json")
    cmd = [PYTHON, os.path.abspath(__file__), "--pysph-child", res_path, "--",
           "--dx", repr(dx), "--tf", repr(end), "--disable-output", "-q", "-d", os.path.join(work, "out")]
    if max_steps:
        cmd += ["--max-steps", str(max_steps)]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    total = time.monotonic() - t0
    if p.returncode != 0 or not os.path.exists(res_path):
        return {"tool": "pysph", "status": "failed (exit %d)" % p.returncode, "stderr": p.stderr[-2000:],
                "total_seconds": total, "command": " ".join(cmd)}
    with open(res_path) as f:
        r = json.load(f)
    # cross-check the loop time against the "Run took: X secs" line PySPH prints
    m = re.search(r"Run took: ([0-9.]+) secs", p.stdout + p.stderr)
    r.update(tool="pysph", status="ok" if r.get("completed") else "incomplete", total_seconds=total,
             run_took_printed=float(m.group(1)) if m else None, command=" ".join(cmd))
    return r


def run_wallbench(binary, scenario, end, work):
    out = os.path.join(work, "wb")
    cmd = [binary, "run", scenario, "--boundary", "dynamic", "--out", out, "--threads", "1", "--no-vtk", "--quiet",
           "--set", "time.end=%r" % end]
    env = dict(os.environ, OMP_NUM_THREADS="1")
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True, env=env)
    total = time.monotonic() - t0
    try:
        with open(os.path.join(out, "summary.json")) as f:
            s = json.load(f)
    except (OSError, ValueError):
        return {"tool": "wallbench", "status": "failed (exit %d)" % p.returncode, "stderr": p.stderr[-2000:],
                "total_seconds": total, "command": " ".join(cmd)}
    settle = (s.get("fair_start") or {}).get("settle") or {}
    return {"tool": "wallbench", "status": s.get("status"), "steps": s.get("steps"), "loop_seconds": s.get("wall_seconds"),
            "total_seconds": total, "n_fluid": s.get("fluid_particles"), "n_boundary": s.get("wall_particles"),
            "t_end": s.get("sim_time"), "dx": s.get("dx"), "settle_steps": settle.get("steps"),
            "settle_wall_seconds": settle.get("wall_seconds"), "settle_ended_by": settle.get("ended_by"),
            "energy": s.get("energy"), "energy_residual_rel": (s.get("drift") or {}).get("energy_residual_rel"),
            "energy_residual_max_rel": (s.get("drift") or {}).get("energy_residual_max_rel"), "command": " ".join(cmd)}


def main():
    if len(sys.argv) > 2 and sys.argv[1] == "--pysph-child":
        return pysph_child(sys.argv[2], sys.argv[4:])
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=os.environ.get("WALLBENCH", "build/bin/wallbench"))
    ap.add_argument("--scenario", default="experiments/dam_break.json")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--dx", type=float, default=0.02, help="must match the scenario's resolution.dx (0.02)")
    ap.add_argument("--end", type=float, default=0.5)
    ap.add_argument("--keep", default=None, help="keep the run folders and a JSON of every run here")
    a = ap.parse_args()
    binary = a.bin if os.path.isabs(a.bin) else os.path.join(REPO, a.bin)
    scenario = a.scenario if os.path.isabs(a.scenario) else os.path.join(REPO, a.scenario)
    with open(scenario) as f:
        sdx = json.load(f)["resolution"]["dx"]
    if abs(sdx - a.dx) > 1e-12:
        sys.exit("--dx %g differs from the scenario's resolution.dx %g" % (a.dx, sdx))
    work = a.keep or tempfile.mkdtemp(prefix="wb_pysph_")
    os.makedirs(work, exist_ok=True)

    print("warm-up: PySPH compiles/loads its extension (untimed, 5 steps) ...", flush=True)
    w = run_pysph(a.dx, a.end, os.path.join(work, "warmup"), max_steps=5)
    if w["status"] not in ("ok", "incomplete"):
        print(w.get("stderr", ""))
        sys.exit("PySPH warm-up failed: %s" % w["status"])

    runs = []
    for r in range(a.repeats):  # alternating, see the header
        wb = run_wallbench(binary, scenario, a.end, os.path.join(work, "wb_%d" % r))
        runs.append(wb)
        print("[%d] wallbench %s: %s steps, loop %s s, total %.2f s" % (r + 1, wb["status"], wb.get("steps"),
              wb.get("loop_seconds"), wb["total_seconds"]), flush=True)
        ps = run_pysph(a.dx, a.end, os.path.join(work, "pysph_%d" % r))
        runs.append(ps)
        print("[%d] pysph     %s: %s steps, loop %s s (printed 'Run took' %s), total %.2f s" % (
            r + 1, ps["status"], ps.get("steps"), ps.get("loop_seconds"), ps.get("run_took_printed"), ps["total_seconds"]),
            flush=True)

    med = {}
    for tool in ("wallbench", "pysph"):
        ok = [x for x in runs if x["tool"] == tool and x["status"] == "ok"]
        if not ok:
            med[tool] = None
            continue
        loop = statistics.median(x["loop_seconds"] for x in ok)
        med[tool] = {"n": len(ok), "steps": statistics.median(x["steps"] for x in ok), "loop": loop,
                     "total": statistics.median(x["total_seconds"] for x in ok), "n_fluid": ok[0]["n_fluid"],
                     "n_boundary": ok[0]["n_boundary"], "rate": ok[0]["n_fluid"] * statistics.median(x["steps"] for x in ok) / loop,
                     "last": ok[-1]}

    print("\ndam break, dx = %g m, t_end = %g s, 1 thread each, %d repeat(s), medians" % (a.dx, a.end, a.repeats))
    print("| tool | fluid / boundary particles | steps | loop s | total s | fluid particle-steps/s (loop) |")
    print("|---|---|---|---|---|---|")
    for tool in ("wallbench", "pysph"):
        m = med[tool]
        if m is None:
            print("| %s | failed | | | | |" % tool)
            continue
        print("| %s | %d / %d | %d | %.2f | %.2f | %.3g |" % (tool, m["n_fluid"], m["n_boundary"], m["steps"], m["loop"],
                                                          m["total"], m["rate"]))
    if med["wallbench"] and med["pysph"]:
        wb, ps = med["wallbench"], med["pysph"]
        print("\nPySPH / wallbench time to solution: loop %.2f, total %.2f (per fluid particle-step: %.2f)" % (
            ps["loop"] / wb["loop"], ps["total"] / wb["total"], wb["rate"] / ps["rate"]))
        l = wb["last"]
        print("wallbench settle (included in its total, not in its loop): %s steps, %.2f s, ended by %s" % (
            l["settle_steps"], l["settle_wall_seconds"] or 0.0, l["settle_ended_by"]))
        e = l["energy"] or {}
        print("wallbench energy residual (summary.json energy.residual): %.4g J = %.3g of E0 = %.6g J "
              "(drift.energy_residual_rel; max over the run %.3g)" % (
                  e.get("residual", float("nan")), l["energy_residual_rel"], e.get("E0", float("nan")),
                  l["energy_residual_max_rel"]))
        print("PySPH: %s, %s; steps = Solver.count; loop = Application.solve wall time ('Run took')" % (
            ps["last"]["kernel"], ps["last"]["integrator"]))
        print("PySPH parameters after rescaling: %s" % json.dumps(ps["last"]["checked"]))
    if a.keep:
        with open(os.path.join(work, "side_by_side.json"), "w") as f:
            json.dump({"runs": runs, "medians": {k: (dict(v, last=None) if v else None) for k, v in med.items()}}, f, indent=1)
        print("runs kept in %s" % work)
    return 0


if __name__ == "__main__":
    sys.exit(main())
