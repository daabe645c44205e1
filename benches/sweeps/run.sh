#!/usr/bin/env bash
# The sweep benchmarks of issue 19 (BENCHMARKS.md, "Sweeps (issue 19)"), one command:
#
#   bash benches/sweeps/run.sh [CASES] [MC_CASES]      (defaults 1000 and 200)
#
# prints a markdown table and the derived figures; about 2 minutes on an idle 2-core machine.
#
# 1. CASES brachistochrone solves, x_f from 5 to 15 (`dymos sweep --grid x_f=5:15:CASES`):
#    cold on 1 and 2 threads (cases per second, parallel efficiency = rate(2) / (2 rate(1))),
#    and warm-started on 1 thread (iterations warm against cold).
# 2. A Monte Carlo of MC_CASES minimum-time climbs: m0 ~ normal(19030.468, 190.3) kg (1% of
#    Dymos' initial mass) and drag-factor ~ uniform(0.9, 1.1), seed 1, on 2 threads: success
#    rate, the t_f distribution (histogram written to benches/sweeps/min_time_climb_tf.svg),
#    cases per second.
# Every wall time is printed with the 1-minute load average at its start and end (the machine
# may be shared). Needs python3 (its sqlite3 module reads the results files).
set -euo pipefail
cd "$(dirname "$0")/../.."
N=${1:-1000}
MC=${2:-200}
export CARGO_TARGET_DIR=${CARGO_TARGET_DIR:-$PWD/target}
# DYMOS=/path/to/dymos runs that binary instead of building one.
if [ -z "${DYMOS:-}" ]; then
  cargo build --release --workspace --bin dymos >/dev/null
  DYMOS=$CARGO_TARGET_DIR/release/dymos
fi
OUT=$(mktemp -d)
trap 'rm -rf "$OUT"' EXIT
load() { cut -d' ' -f1 /proc/loadavg; }

# run NAME ARGS...: one sweep, timed; prints "NAME seconds load_start load_end".
run() {
  local name=$1
  shift
  local l0 t0 t1
  l0=$(load)
  t0=$(date +%s.%N)
  "$DYMOS" sweep "$@" --out "$OUT/$name.db" -q >/dev/null || true
  t1=$(date +%s.%N)
  echo "$name $(python3 -c "print(f'{$t1 - $t0:.2f}')") $l0 $(load)" >>"$OUT/times"
}

run cold1 brachistochrone --grid "x_f=5:15:$N" --jobs 1
run cold2 brachistochrone --grid "x_f=5:15:$N" --jobs 2
run warm1 brachistochrone --grid "x_f=5:15:$N" --jobs 1 --warm-start
run mc min-time-climb --random "m0=normal(19030.468,190.3)" --random "drag-factor=uniform(0.9,1.1)" \
  --cases "$MC" --seed 1 --jobs 2 --plot benches/sweeps/min_time_climb_tf.svg

python3 - "$OUT" "$N" "$MC" <<'PY'
import sqlite3, statistics, sys
out, n, mc = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
times = {}
for line in open(f"{out}/times"):
    name, s, l0, l1 = line.split()
    times[name] = (float(s), l0, l1)

def q(name, sql):
    return sqlite3.connect(f"{out}/{name}.db").execute(sql).fetchall()

def summary(name):
    rows = q(name, "SELECT success, iterations, objective, seconds FROM results")
    ok = [r for r in rows if r[0]]
    return rows, ok

print(f"| run | cases | converged | wall s | cases/s | iterations (mean) | load at start/end |")
print(f"|---|---:|---:|---:|---:|---:|---|")
rate = {}
for name in ["cold1", "cold2", "warm1", "mc"]:
    rows, ok = summary(name)
    s, l0, l1 = times[name]
    rate[name] = len(rows) / s
    its = statistics.mean(r[1] for r in rows if r[1] is not None)
    print(f"| {name} | {len(rows)} | {len(ok)} | {s:.2f} | {rate[name]:.2f} | {its:.2f} | {l0}/{l1} |")
print()
print(f"parallel efficiency (2 threads): {rate['cold2'] / (2 * rate['cold1']):.2f}")
cold = dict(q("cold1", "SELECT case_index, iterations FROM results"))
warm = dict(q("warm1", "SELECT case_index, iterations FROM results"))
print(f"iterations: cold {sum(cold.values())}, warm {sum(warm.values())} "
      f"(warm/cold {sum(warm.values()) / sum(cold.values()):.3f})")
oc = dict(q("cold1", "SELECT case_index, objective FROM results"))
ow = dict(q("warm1", "SELECT case_index, objective FROM results"))
print(f"largest |t_f warm - t_f cold|: {max(abs(ow[k] - oc[k]) for k in oc):.3e} s")
single = [r[0] for r in q("cold1", "SELECT seconds FROM results")]
print(f"per-case seconds on 1 thread: mean {statistics.mean(single):.4f}, median {statistics.median(single):.4f}")
rows, ok = summary("mc")
tf = sorted(r[2] for r in ok)
print(f"Monte Carlo: {len(ok)}/{len(rows)} converged ({100 * len(ok) / len(rows):.1f}%); "
      f"t_f mean {statistics.mean(tf):.3f} s, sd {statistics.stdev(tf):.3f} s, "
      f"min {tf[0]:.3f}, median {statistics.median(tf):.3f}, max {tf[-1]:.3f}")
mcs = [r[3] for r in rows]
print(f"Monte Carlo per-case seconds: mean {statistics.mean(mcs):.3f}")
PY
