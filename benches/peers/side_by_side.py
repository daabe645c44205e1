"""Side-by-side whole-solve times of issue 17's six cases: `dymos run` against the CasADi +
IPOPT peer (`casadi_peers.py`) and the Dymos-from-PyPI peer (`dymos_peers.py`).

Interleaved in one run: per case and repeat, one dymos-rs run, one CasADi run and (for the
first DYMOS_REPEATS repeats) one Dymos run; median of the repeats. Every time is taken
inside its process, so no interpreter or process start-up is counted: dymos-rs'
`time_s.total` of `--json -` (build, transcription, model set-up, sparsity, coloring with
the cache off, the solve; no files written), CasADi's `time_s` (expressions, `nlpsol`, the
solve), Dymos' `time_s` (model, `setup`, `final_setup`, `run_driver` with its coloring).
The load average is read before and after each case. Usage:

    python side_by_side.py PATH/TO/dymos [REPEATS] [DYMOS_REPEATS] [CASE ...]

Run with a virtual environment's Python that has `casadi` and `dymos` installed
(DYMOS_REPEATS 0 skips Dymos). The raw rows go to stderr as JSON lines. Every process runs
with OPENBLAS_NUM_THREADS=OMP_NUM_THREADS=MKL_NUM_THREADS=1 (dymos-rs is single-threaded).
"""
import json
import os
import statistics
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent

# Every solver single-threaded, as dymos-rs is: OpenBLAS' threads (numpy/scipy's, under
# SLSQP, and MUMPS') fight over a loaded machine's cores (SLSQP took 10x longer with them).
ENV = {**os.environ, "OPENBLAS_NUM_THREADS": "1", "OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1"}

# case -> (label, `dymos run` arguments)
CASES = {
    "brach-radau-10": ("brachistochrone Radau 10x3", ["brachistochrone", "--segments", "10"]),
    "brach-radau-50": ("brachistochrone Radau 50x3", ["brachistochrone", "--segments", "50"]),
    "brach-gl-10": ("brachistochrone GL 10x3",
                    ["brachistochrone", "--transcription", "gauss-lobatto", "--segments", "10"]),
    "lcb-radau-50": ("length-constrained brachistochrone Radau 50x3 (uncompressed)",
                     ["length-constrained-brachistochrone"]),
    "climb-gl-15": ("min-time climb GL 15x3", ["min-time-climb"]),
    "climb-radau-50": ("min-time climb Radau 50x3",
                       ["min-time-climb", "--transcription", "radau", "--segments", "50"]),
}


def ours(dymos, case):
    args = CASES[case][1]
    out = subprocess.run(
        [dymos, "run", *args, "--no-files", "--no-coloring-cache", "-q", "--json", "-"],
        check=True, capture_output=True, text=True, env=ENV,
    ).stdout
    j = json.loads(out)
    return {"time_s": j["time_s"]["total"], "iterations": j["iterations"],
            "objective": j["objective"], "status": j["status"]}


# A Dymos solve slower than this is reported as "> TIMEOUT_S" (SLSQP on the larger grids).
TIMEOUT_S = 900


def peer(script, case, timeout=None):
    try:
        out = subprocess.run(
            [sys.executable, str(HERE / script), case],
            check=True, capture_output=True, text=True, timeout=timeout, env=ENV,
        ).stdout
    except subprocess.TimeoutExpired:
        return {"time_s": float(timeout), "iterations": "?", "objective": float("nan"),
                "timed_out": True}
    return json.loads(out.strip().splitlines()[-1])


def cell(rows):
    t = [r["time_s"] for r in rows]
    r0 = rows[0]
    return statistics.median(t), (
        f"{statistics.median(t):.4f} ({min(t):.4f}-{max(t):.4f}), {r0['iterations']}, "
        f"{r0['objective']:.7g}"
    )


def main():
    dymos = sys.argv[1]
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 5
    dymos_repeats = int(sys.argv[3]) if len(sys.argv) > 3 else 1
    cases = sys.argv[4:] or list(CASES)
    print("| case | dymos-rs: median s (min-max), it., objective | CasADi 3.8.2 + IPOPT | Dymos 1.15.1 + SLSQP | CasADi / ours | Dymos / ours | load avg (before-after) |")
    print("|---|---|---|---|---:|---:|---|")
    for case in cases:
        load0 = os.getloadavg()[0]
        a, b, c = [], [], []
        for k in range(repeats):
            a.append(ours(dymos, case))
            b.append(peer("casadi_peers.py", case))
            if k < dymos_repeats:
                c.append(peer("dymos_peers.py", case, TIMEOUT_S))
            for name, rows in (("dymos-rs", a), ("casadi", b), ("dymos", c)):
                if rows and len(rows) == k + 1:
                    print(json.dumps({"case": case, "who": name, **rows[-1]}), file=sys.stderr, flush=True)
        load1 = os.getloadavg()[0]
        ma, ca_ = cell(a)
        mb, cb = cell(b)
        if c:
            mc, cc = cell(c)
            cc += f" (n={len(c)})"
            if any(r.get("timed_out") for r in c):
                cc = f"> {TIMEOUT_S} s (killed)"
            rc = f"{mc / ma:.0f}x"
        else:
            cc, rc = "not run", "-"
        print(f"| {CASES[case][0]} | {ca_} | {cb} | {cc} | {mb / ma:.1f}x | {rc} | {load0:.1f}-{load1:.1f} |",
              flush=True)


if __name__ == "__main__":
    main()
