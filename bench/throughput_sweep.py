#!/usr/bin/python3
"""Throughput sweep: every boundary plugin at several particle spacings and thread counts.

Usage (from anywhere; paths are relative to the repository root):
  /usr/bin/python3 bench/throughput_sweep.py [--bin build/bin/wallbench]
      [--scenario experiments/dam_break.json] [--spacings 0.04,0.02,0.01,0.005]
      [--boundaries dynamic,ferrari,...] [--threads 1,2] [--end SECONDS[,SECONDS...]]
      [--end-per-dx 1.5] [--repeats 1] [--timeout 3600] [--out results/bench]

The binary is --bin, else $WALLBENCH, else build/bin/wallbench (relative to the repository root).

What is measured, and why this way:
  * Every run is `wallbench run SCENARIO --boundary B --threads N --quiet --no-vtk --set
    settle.enabled=false time.end=T resolution.dx=DX`. The fair-start settle phase is switched OFF:
    it is part of our physical procedure, not of the throughput measure (its length depends on the
    plugin's damping, not on the cost per step), and summary.json's wall_seconds times the main loop
    only anyway. So the runs start from the unsettled lattice at rest.
  * Run length: a few hundred steps per run. time.max_steps is NOT used to cut runs short: reaching
    it before time.end makes the run status "failed" (core/src/run_case.cpp). Instead time.end is
    scaled with dx: T = end_per_dx * dx (dt ~ cfl h / c0 ~ 4.5e-3 dx s for the dam break, so the
    default 1.5 s/m gives ~330 steps; plugins with an extra stiffness bound on dt take more steps).
    --end overrides it with one time for all spacings or one per spacing. The flow is the first
    instants of the collapse, so this measures the cost per step of a nearly hydrostatic column.
  * Throughput is fluid particle-steps per second of the main loop (summary.json:
    fluid_particles * steps / wall_seconds); ns per particle-step = 1e9 / throughput.
  * Peak RSS is the run's own VmHWM (MiB of the whole process: start-up, plugin, series rows),
    polled here and also reported by summary.json peak_memory_mb (the two agree; see proc_hwm_kb). Bytes per fluid particle beyond a fixed start-up amount come
    from a least-squares line of peak RSS against fluid particle count over the spacings, per plugin
    at 1 thread (the wall particles grow only like 1/dx, so they end up mostly in the intercept).
  * Stage shares: profile_seconds {neighbours, rates, boundary, integrate, diagnostics} divided by
    wall_seconds; "other" is the rest of the loop (series rows, sensors, progress checks).
  * --repeats R > 1: the R repeats of each configuration are interleaved (all configurations once,
    then again) so that a burst of load on this shared machine hits different configurations; the
    row reports the median wall time / throughput and the stage shares of the median run.
  * A run that fails (non-zero exit, missing summary, non-ok status, timeout) is a row with its
    status; it never stops the sweep and is left out of the ratios and fits.

Writes OUT/bench.md, OUT/bench.csv, OUT/bench.json and OUT/throughput.png (throughput against fluid
particle count, log x, one colour per plugin, solid 1 thread, dashed 2 threads); the per-run folders
are kept under OUT/runs/. Prints the cost of each plugin relative to `dynamic` (ratio of ns per
particle-step at the same spacing and threads), the 2-thread / 1-thread speed-up per plugin and the
linearity figure (ns per particle-step at the largest over that at the smallest particle count).
Timings are never asserted: the machine is shared; look at the load column.
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STAGES = ["neighbours", "rates", "boundary", "integrate", "diagnostics"]
DEFAULT_END_PER_DX = 1.5  # s of simulated time per m of dx: ~330 steps of the dam break


def repo_path(p):
    """A relative path means relative to the repository root, whatever the working directory."""
    return p if os.path.isabs(p) else os.path.join(REPO, p)


def floats(text):
    return [float(v) for v in text.split(",") if v.strip()]


def plugin_names(binary):
    """`wallbench plugins`: the first word of each non-indented line is a plugin name."""
    out = subprocess.run([binary, "plugins"], capture_output=True, text=True, check=True).stdout
    return [line.split()[0] for line in out.splitlines() if line.strip() and not line[0].isspace()]


def proc_hwm_kb(pid):
    """VmHWM of a running process (kB), None once it has gone.

    An independent check of summary.json peak_memory_mb. That figure once came from
    getrusage(RUSAGE_SELF).ru_maxrss, which Linux carries across fork + execve, so it reported at
    least the RSS of whatever launched wallbench (a Python launcher holding 210 MB made a
    1250-particle run report 210 MB); the core now reads its own VmHWM, as this does. VmHWM belongs
    to the address space made by execve. Polled: the last reading before exit can miss a rise in
    the final 50 ms, which for these runs (memory allocated at set-up) is nothing.
    """
    try:
        with open("/proc/%d/status" % pid) as f:
            for line in f:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1])
    except (OSError, ValueError):
        return None
    return None


def run_once(binary, scenario, boundary, dx, threads, end, run_dir, timeout, extra_sets=()):
    """One wallbench run; returns a dict of what summary.json says (or why there is none)."""
    os.makedirs(run_dir, exist_ok=True)
    summary_path = os.path.join(run_dir, "summary.json")
    if os.path.exists(summary_path):
        os.remove(summary_path)  # a stale summary must not pass for this run
    cmd = [binary, "run", scenario, "--boundary", boundary, "--out", run_dir, "--threads", str(threads),
           "--quiet", "--no-vtk",
           # --set takes several values: keep it last so it cannot swallow the scenario positional
           "--set", "settle.enabled=false", "time.end=%.10g" % end, "resolution.dx=%.10g" % dx] + list(extra_sets)
    load = os.getloadavg()[0]
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    t0 = time.monotonic()
    err = open(os.path.join(run_dir, "stderr.txt"), "w+")
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err, env=env)
    hwm_kb, rc = None, None
    # Poll the child's own high-water mark while it runs (proc_hwm_kb), a check of summary.json's
    # peak_memory_mb. 20 Hz costs nothing measurable.
    while True:
        hwm_kb = proc_hwm_kb(proc.pid) or hwm_kb
        try:
            rc = proc.wait(timeout=0.05)
            break
        except subprocess.TimeoutExpired:
            if time.monotonic() - t0 > timeout:
                proc.kill()
                proc.wait()
                break
    process_s = time.monotonic() - t0
    err.seek(0)
    stderr = err.read() if rc is not None else "timeout after %g s" % timeout
    err.close()
    rec = {"boundary": boundary, "dx": dx, "threads": threads, "end": end, "load_1min": load,
           "process_seconds": process_s, "exit_code": rc, "command": " ".join(cmd)}
    try:
        with open(summary_path) as f:
            s = json.load(f)
    except (OSError, ValueError):
        tail = stderr.strip().splitlines()[-1:] if stderr.strip() else []
        rec.update(status="timeout" if rc is None else "no summary (exit %s)" % rc,
                   message=tail[0] if tail else "")
        return rec
    rec.update(status=s.get("status", "?"), message=s.get("message", ""),
               fluid=s.get("fluid_particles"), wall=s.get("wall_particles"), steps=s.get("steps"),
               wall_seconds=s.get("wall_seconds"), summary_peak_mb=s.get("peak_memory_mb"),
               peak_mb=hwm_kb / 1024.0 if hwm_kb else None,
               profile=s.get("profile_seconds", {}),
               energy_residual_rel=(s.get("drift") or {}).get("energy_residual_rel"))
    if rec["status"] == "ok" and rec["wall_seconds"]:
        # recomputed from the counts (same as summary.json particle_steps_per_second)
        rec["rate"] = rec["fluid"] * rec["steps"] / rec["wall_seconds"]
        rec["ns_per_ps"] = 1e9 / rec["rate"]
        # time to solution per simulated second: what a plugin's extra dt bound costs on top of ns/ps
        rec["loop_s_per_sim_s"] = rec["wall_seconds"] / end
        rec["shares"] = {k: rec["profile"].get(k, 0.0) / rec["wall_seconds"] for k in STAGES}
        rec["shares"]["other"] = max(0.0, 1.0 - sum(rec["shares"].values()))
    return rec


def combine(reps):
    """One row from the repeats of one configuration: the median run (by wall time) of the ok ones."""
    ok = [r for r in reps if r.get("status") == "ok" and "rate" in r]
    if not ok:
        return dict(reps[-1], repeats=len(reps), repeats_ok=0)
    ok.sort(key=lambda r: r["wall_seconds"])
    row = dict(ok[(len(ok) - 1) // 2])  # lower median run, for the shares and counts
    row["wall_seconds"] = statistics.median(r["wall_seconds"] for r in ok)
    row["rate"] = statistics.median(r["rate"] for r in ok)
    row["ns_per_ps"] = 1e9 / row["rate"]
    row["loop_s_per_sim_s"] = row["wall_seconds"] / row["end"]
    peaks = [r["peak_mb"] for r in ok if r.get("peak_mb") is not None]
    row["peak_mb"] = statistics.median(peaks) if peaks else None
    row["repeats"], row["repeats_ok"] = len(reps), len(ok)
    if len(ok) < len(reps):
        row["status"] = "ok (%d/%d)" % (len(ok), len(reps))
    return row


def linear_fit(xs, ys):
    """Least-squares y = a + b x; None when the x do not span a line."""
    n = len(xs)
    if n < 2:
        return None
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    if sxx == 0:
        return None
    b = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    return my - b * mx, b


def fmt(v, spec):
    return "" if v is None else format(v, spec)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--bin", default=os.environ.get("WALLBENCH", "build/bin/wallbench"))
    ap.add_argument("--scenario", default="experiments/dam_break.json")
    ap.add_argument("--spacings", default="0.04,0.02,0.01,0.005", help="dx list (a/25, a/50, a/100, a/200 for a = 1 m)")
    ap.add_argument("--boundaries", default=None, help="comma list (default: every plugin of `wallbench plugins`)")
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--end", default=None, help="simulated end time: one value, or one per spacing (default: end-per-dx * dx)")
    ap.add_argument("--end-per-dx", type=float, default=DEFAULT_END_PER_DX)
    ap.add_argument("--repeats", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=3600.0, help="per run, seconds")
    ap.add_argument("--out", default="results/bench")
    ap.add_argument("--set", dest="sets", action="append", default=[], metavar="KEY=VALUE",
                    help="extra scenario override passed to every run (repeatable)")
    a = ap.parse_args()

    binary, scenario, out = repo_path(a.bin), repo_path(a.scenario), repo_path(a.out)
    spacings = floats(a.spacings)
    threads = [int(t) for t in a.threads.split(",") if t.strip()]
    if a.end is None:
        ends = [a.end_per_dx * dx for dx in spacings]
    else:
        ends = floats(a.end)
        if len(ends) == 1:
            ends *= len(spacings)
        if len(ends) != len(spacings):
            sys.exit("--end: give one value or one per spacing")
    boundaries = a.boundaries.split(",") if a.boundaries else plugin_names(binary)
    os.makedirs(out, exist_ok=True)

    configs = [(b, dx, end, t) for b in boundaries for dx, end in zip(spacings, ends) for t in threads]
    reps = {c: [] for c in configs}
    total = len(configs) * a.repeats
    k = 0
    for r in range(a.repeats):  # interleaved repeats (see the header)
        for c in configs:
            b, dx, end, t = c
            k += 1
            run_dir = os.path.join(out, "runs", "%s_dx%g_t%d_r%d" % (b, dx, t, r))
            rec = run_once(binary, scenario, b, dx, t, end, run_dir, a.timeout, a.sets)
            reps[c].append(rec)
            print("[%d/%d] %-15s dx=%-6g threads=%d end=%-8.4g load=%.2f %-10s %s" % (
                k, total, b, dx, t, end, rec["load_1min"], rec["status"],
                "%d steps, %.3f s, %.0f ns/particle-step" % (rec["steps"], rec["wall_seconds"], rec["ns_per_ps"])
                if "rate" in rec else rec.get("message", "")), flush=True)
    rows = [combine(reps[c]) for c in configs]
    good = {(r["boundary"], r["dx"], r["threads"]): r for r in rows if "rate" in r}

    # Memory: peak RSS = start-up + bytes_per_particle * fluid, per plugin at 1 thread.
    memory = {}
    for b in boundaries:
        pts = [(r["fluid"], r["peak_mb"]) for r in rows if r["boundary"] == b and r["threads"] == 1 and "rate" in r
               and r.get("peak_mb") is not None]
        fit = linear_fit([p[0] for p in pts], [p[1] for p in pts])
        memory[b] = None if fit is None else {"startup_mb": fit[0], "bytes_per_fluid_particle": fit[1] * 1024 * 1024,
                                              "points": len(pts)}

    # ---- tables ----
    cols = ["boundary", "dx", "threads", "status", "fluid", "wall", "steps", "end", "wall_seconds", "rate",
            "ns_per_ps", "loop_s_per_sim_s", "peak_mb", "summary_peak_mb"] + ["share_" + s for s in STAGES + ["other"]] + ["load_1min", "repeats_ok"]
    with open(os.path.join(out, "bench.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for r in rows:
            sh = r.get("shares", {})
            w.writerow([r.get(c) if not c.startswith("share_") else sh.get(c[6:]) for c in cols])
    with open(os.path.join(out, "bench.json"), "w") as f:
        json.dump({"binary": binary, "scenario": scenario, "settle": "disabled (throughput of the main loop only)",
                   "spacings": spacings, "ends": ends, "threads": threads, "repeats": a.repeats,
                   "cores": os.cpu_count(), "rows": rows, "runs": [x for c in configs for x in reps[c]],
                   "memory_fit": memory}, f, indent=1, default=str)

    md = ["# wallbench throughput sweep", "",
          "Scenario `%s`, settle phase off (main-loop throughput only), time.end = %s s per spacing, "
          "%d repeat(s) (median), %d cores. Stage shares are profile_seconds / wall_seconds. "
          "peak MB = the process's own VmHWM (polled); summary MB = summary.json peak_memory_mb (VmHWM "
          "read by the run itself: the two should agree)." % (
              os.path.relpath(scenario, REPO), ", ".join("%.4g" % e for e in ends), a.repeats, os.cpu_count() or 0), "",
          "| plugin | dx | thr | status | fluid | wall | steps | loop s | Mpart-steps/s | ns/part-step | loop s/sim s | peak MB | summary MB "
          "| neigh | rates | bound | integ | diag | other | load |",
          "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for r in rows:
        sh = r.get("shares", {})
        md.append("| %s | %g | %d | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
            r["boundary"], r["dx"], r["threads"], r["status"], r.get("fluid", ""), r.get("wall", ""), r.get("steps", ""),
            fmt(r.get("wall_seconds"), ".3f"), fmt(r["rate"] / 1e6 if "rate" in r else None, ".3f"),
            fmt(r.get("ns_per_ps"), ".0f"), fmt(r.get("loop_s_per_sim_s"), ".1f"), fmt(r.get("peak_mb"), ".1f"), fmt(r.get("summary_peak_mb"), ".1f"),
            " | ".join(fmt(100 * sh[s], ".0f") + " %" if s in sh else "" for s in STAGES + ["other"]),
            fmt(r.get("load_1min"), ".2f")))
    md += ["", "## Memory (1 thread): peak RSS (VmHWM) = start-up + bytes x fluid particles (least squares over the spacings)", "",
           "| plugin | start-up MB | bytes / fluid particle | points |", "|---|---|---|---|"]
    for b in boundaries:
        m = memory[b]
        md.append("| %s | %s | %s | %s |" % (b, fmt(m and m["startup_mb"], ".1f"),
                                               fmt(m and m["bytes_per_fluid_particle"], ".0f"), m["points"] if m else 0))

    # ---- derived figures (also printed) ----
    lines = ["", "## Cost relative to dynamic (ns/particle-step ratio, same dx and threads)", ""]
    if any(k[0] == "dynamic" for k in good):
        lines.append("| plugin | " + " | ".join("dx %g t%d" % (dx, t) for dx in spacings for t in threads) + " |")
        lines.append("|---|" + "---|" * (len(spacings) * len(threads)))
        for b in boundaries:
            cells = []
            for dx in spacings:
                for t in threads:
                    r, ref = good.get((b, dx, t)), good.get(("dynamic", dx, t))
                    cells.append("%.2f" % (r["ns_per_ps"] / ref["ns_per_ps"]) if r and ref else "-")
            lines.append("| %s | %s |" % (b, " | ".join(cells)))
    else:
        lines.append("(no successful `dynamic` run to compare with)")
    if 1 in threads and 2 in threads:
        lines += ["", "## Speed-up 2 threads / 1 thread (throughput ratio)", "",
                  "| plugin | " + " | ".join("dx %g" % dx for dx in spacings) + " |", "|---|" + "---|" * len(spacings)]
        for b in boundaries:
            cells = []
            for dx in spacings:
                r1, r2 = good.get((b, dx, 1)), good.get((b, dx, 2))
                cells.append("%.2f" % (r2["rate"] / r1["rate"]) if r1 and r2 else "-")
            lines.append("| %s | %s |" % (b, " | ".join(cells)))
    lines += ["", "## Linearity: ns/particle-step at the largest / at the smallest fluid particle count "
              "(1.00 = cost exactly proportional to N)", "", "| plugin | threads | N small | N large | ratio |",
              "|---|---|---|---|---|"]
    for b in boundaries:
        for t in threads:
            rs = sorted((r for k, r in good.items() if k[0] == b and k[2] == t), key=lambda r: r["fluid"])
            if len(rs) >= 2:
                lines.append("| %s | %d | %d | %d | %.2f |" % (b, t, rs[0]["fluid"], rs[-1]["fluid"],
                                                              rs[-1]["ns_per_ps"] / rs[0]["ns_per_ps"]))
            else:
                lines.append("| %s | %d | - | - | - |" % (b, t))
    md += lines
    with open(os.path.join(out, "bench.md"), "w") as f:
        f.write("\n".join(md) + "\n")
    print("\n".join(lines))
    # The machine is shared: a 1-minute load average above (cores - threads) at the start of a run
    # means that run had to share its cores, and its time is an upper bound.
    busy = [r for c in configs for r in reps[c] if r["load_1min"] > (os.cpu_count() or 1) - r["threads"] + 0.5]
    if busy:
        print("\nWARNING: %d of %d runs started with the 1-min load average above cores - threads + 0.5 "
              "(see the load column): their times include waiting for a core." % (len(busy), total))
    print("\nmemory (1 thread): " + "; ".join(
        "%s %.0f B/particle + %.1f MB" % (b, m["bytes_per_fluid_particle"], m["startup_mb"]) for b, m in memory.items() if m))

    # ---- figure (matplotlib is optional for the tables: a missing one only skips the PNG) ----
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib missing (Debian python3-matplotlib; run with /usr/bin/python3): throughput.png not written")
    else:
        fig, ax = plt.subplots(figsize=(7.5, 5))
        colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
        for i, b in enumerate(boundaries):
            for t in threads:
                rs = sorted((r for k, r in good.items() if k[0] == b and k[2] == t), key=lambda r: r["fluid"])
                if rs:
                    ax.plot([r["fluid"] for r in rs], [r["rate"] for r in rs], marker="o",
                            linestyle="-" if t == 1 else "--", color=colours[i % len(colours)],
                            label="%s, %d thread%s" % (b, t, "" if t == 1 else "s"))
        ax.set_xscale("log")
        ax.set_ylim(bottom=0)
        ax.set_xlabel("fluid particles")
        ax.set_ylabel("fluid particle-steps per second (main loop)")
        ax.set_title("wallbench throughput, %s, settle off" % os.path.basename(scenario))
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, ncol=2)
        fig.tight_layout()
        fig.savefig(os.path.join(out, "throughput.png"), dpi=120)
    print("\nwrote %s/bench.md, bench.csv, bench.json, throughput.png" % os.path.relpath(out, os.getcwd()))
    return 0


if __name__ == "__main__":
    sys.exit(main())
