"""Side-by-side whole-solve times: `dymos run brachistochrone` against the CasADi peer.

Interleaved in one run (dymos, CasADi, dymos, CasADi, ... per grid), median of REPEATS.
Both times are taken inside their process: dymos' `time_s.total` of `--json -` (build,
transcription, model set-up, sparsity, coloring with the cache off, the solve) and the peer's
`time_s` (expressions, `nlpsol`, the solve), so neither includes interpreter or process
start-up. Usage:

    python side_by_side.py PATH/TO/dymos [REPEATS] [SEGMENTS ...]

Run with the virtual environment's Python that has `casadi` installed.
"""
import json
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def ours(dymos, segments):
    out = subprocess.run(
        [dymos, "run", "brachistochrone", "--no-files", "--no-coloring-cache", "-q",
         "--segments", str(segments), "--json", "-"],
        check=True, capture_output=True, text=True,
    ).stdout
    j = json.loads(out)
    return j["time_s"]["total"], j["iterations"], j["objective"]


def peer(segments):
    out = subprocess.run(
        [sys.executable, str(HERE / "casadi_brachistochrone.py"), str(segments)],
        check=True, capture_output=True, text=True,
    ).stdout
    j = json.loads(out.strip().splitlines()[-1])
    return j["time_s"], j["iterations"], j["t_f"]


def main():
    dymos = sys.argv[1]
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    grids = [int(s) for s in sys.argv[3:]] or [10, 50]
    print("| grid | ours: median s (min-max), it., t_f | CasADi 3.8 + IPOPT: median s (min-max), it., t_f | CasADi / ours |")
    print("|---|---|---|---|")
    for seg in grids:
        a, b = [], []
        for _ in range(repeats):
            a.append(ours(dymos, seg))
            b.append(peer(seg))
        ta = [t for t, _, _ in a]
        tb = [t for t, _, _ in b]
        ma, mb = statistics.median(ta), statistics.median(tb)
        print(
            f"| Radau {seg}x3 | {ma:.4f} ({min(ta):.4f}-{max(ta):.4f}), {a[0][1]}, {a[0][2]:.7f} "
            f"| {mb:.4f} ({min(tb):.4f}-{max(tb):.4f}), {b[0][1]}, {b[0][2]:.7f} | {mb / ma:.1f}x |",
            flush=True,
        )


if __name__ == "__main__":
    main()
