#!/usr/bin/env bash
# A tiny study (two scenarios, two plugins, a sweep over one plugin's parameter whose last value the
# plugin refuses) run twice: by one process (--jobs 2) and under `mpirun --oversubscribe -n 3`.
# Passes when the MPI run spread its cases over the ranks and wrote the same rows with the same
# figures (every column of comparison.csv but the timing, memory and log-path ones, and every column
# of ranking.csv) and the same plot files, the refused cases being rows with status failed.
# Each case runs with one thread in both, so the figures are equal to the last digit.
#   test_mpi_study.sh WALLBENCH MPIEXEC SOURCE_DIR WORK_DIR
set -euo pipefail
wallbench=$1 mpiexec=$2 source=$3 work=$4
rm -rf "$work"
mkdir -p "$work"
# Open MPI refuses to start as root unless told; CI runs this as root in a container.
if [ "$(id -u)" -eq 0 ]; then export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1; fi
export OMP_WAIT_POLICY=passive
study=("$source/experiments/dam_break.json" "$source/experiments/tilted_tank.json"
       --boundaries dynamic,lennard_jones --sweep boundary.params_by_plugin.lennard_jones.D=10,20,-5
       --set resolution.dx=0.1 --set time.end=0.05 --threads-per-case 1)

"$wallbench" compare "${study[@]}" --jobs 2 --out "$work/single" > "$work/single.md" 2> "$work/single.err" ||
  { echo "single-process study failed:"; cat "$work/single.err"; exit 1; }
"$mpiexec" --oversubscribe -n 3 "$wallbench" compare "${study[@]}" --out "$work/mpi" > "$work/mpi.md" 2> "$work/mpi.err" ||
  { echo "the study under mpirun failed:"; cat "$work/mpi.err"; exit 1; }

fail=0
for rank in 1 2; do
  grep -q "rank $rank: " "$work/mpi.err" || { echo "FAIL: rank $rank ran no case"; fail=1; }
done
grep -q "over 3 MPI ranks" "$work/mpi.err" || { echo "FAIL: rank 0 did not distribute (no 'over 3 MPI ranks')"; fail=1; }

/usr/bin/python3 - "$work/single" "$work/mpi" <<'PY' || fail=1
import csv, os, sys
a, b = sys.argv[1], sys.argv[2]
skip = {"wall_seconds", "particle_steps_per_second", "peak_memory_mb", "elapsed_s", "log"}
def rows(path, drop):
    with open(path, newline="") as f:
        r = list(csv.DictReader(f))
    return sorted(tuple((k, v) for k, v in row.items() if k not in drop) for row in r)
bad = 0
tables = [os.path.join(s, "comparison.csv") for s in ("dam_break", "tilted_tank")] + ["ranking.csv"]
for t in tables:
    x, y = rows(os.path.join(a, t), skip), rows(os.path.join(b, t), skip)
    if not x:
        print("FAIL: %s has no rows" % t); bad = 1
    if x != y:
        print("FAIL: %s differs between the single-process and the MPI run" % t)
        for p, q in zip(x, y):
            if p != q: print("  single:", dict(p)); print("  mpi:   ", dict(q))
        bad = 1
    else:
        print("ok: %s: %d rows, the same in both runs" % (t, len(x)))
D = "boundary.params_by_plugin.lennard_jones.D"
for s in ("dam_break", "tilted_tank"):
    with open(os.path.join(b, s, "comparison.csv"), newline="") as f:
        st = {(r["boundary"], r[D]): r["status"] for r in csv.DictReader(f)}
    want = {("dynamic", ""): "ok", ("lennard_jones", "10"): "ok", ("lennard_jones", "20"): "ok", ("lennard_jones", "-5"): "failed"}
    if st != want:
        print("FAIL: %s rows under MPI: %s, expected %s" % (s, st, want)); bad = 1
    else:
        print("ok: %s: the 4 expected rows, D=-5 failed (the plugin refuses it)" % s)
for s in ("dam_break", "tilted_tank"):
    pa = sorted(os.listdir(os.path.join(a, s, "plots"))) if os.path.isdir(os.path.join(a, s, "plots")) else []
    pb = sorted(os.listdir(os.path.join(b, s, "plots"))) if os.path.isdir(os.path.join(b, s, "plots")) else []
    if not pa or pa != pb:
        print("FAIL: %s plots differ: %s vs %s" % (s, pa, pb)); bad = 1
    else:
        print("ok: %s: the same %d plot files" % (s, len(pa)))
sys.exit(bad)
PY
if [ $fail -ne 0 ]; then echo "--- mpi stderr"; cat "$work/mpi.err"; exit 1; fi
echo "PASS: the study under mpirun -n 3 equals the single-process run"
