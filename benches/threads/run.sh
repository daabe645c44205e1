#!/usr/bin/env bash
# Threads inside one large solve (issue 19): the brachistochrone (Radau order 3) at
# 1,000 / 3,000 / 10,000 segments solved with --threads 1 and --threads 2, one row per
# run: wall-clock and CPU seconds of the whole process (/usr/bin/time), the solve's
# seconds and iterations (--json), the objective's bits (must not change) and the load.
# Usage: DYMOS=target/release/dymos bash benches/threads/run.sh [SEGMENTS ...]
set -euo pipefail
DYMOS=${DYMOS:-target/release/dymos}
SEGS=${*:-1000 3000 10000}
tmp=$(mktemp -d)
echo "segments threads load1 wall_s cpu_s solve_s iterations s_per_iter objective"
for n in $SEGS; do
  for t in 1 2; do
    load=$(cut -d' ' -f1 /proc/loadavg)
    /usr/bin/time -f "%e %U %S" -o "$tmp/time" "$DYMOS" run brachistochrone --segments "$n" \
      --no-files -q --recovery off --threads "$t" --json "$tmp/r.json" > /dev/null 2>&1
    read -r wall user sys < "$tmp/time"
    python3 - "$n" "$t" "$load" "$wall" "$user" "$sys" "$tmp/r.json" <<'PY'
import json, sys
n, t, load, wall, user, sys_, path = sys.argv[1:]
d = json.load(open(path))
solve, it = d["time_s"]["solve"], d["iterations"]
print(n, t, load, wall, f"{float(user) + float(sys_):.2f}", f"{solve:.3f}", it,
      f"{solve / it:.4f}", repr(d["objective"]))
PY
  done
done
rm -rf "$tmp"
