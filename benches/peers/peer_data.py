"""The minimum-time climb's tables for the peers, read from the repository's copies of
Dymos 1.15.1's data (the same files dymos-rs embeds): the 1976 atmosphere (altitude in ft,
temperature in degR, density in slug/ft^3) and the maximum-thrust table (Mach x altitude
in ft, lbf)."""
import csv
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
_ATM = ROOT / "crates/dymos-components/data/us1976_atmosphere_dymos.csv"
_THR = ROOT / "crates/dymos-problems/data/min_time_climb/max_thrust_dymos_table.csv"

with open(_ATM) as f:
    _rows = [r for r in csv.DictReader(f)]
ATM_FT = [float(r["alt_ft"]) for r in _rows]
ATM_TEMP = [float(r["temp_degR"]) for r in _rows]
ATM_RHO = [float(r["rho_slug_per_ft3"]) for r in _rows]

with open(_THR) as f:
    _lines = [line.strip().split(",") for line in f if line.strip()]
THRUST_MACH = [float(c[2:]) for c in _lines[0][1:]]
THRUST_H_FT = [float(r[0]) for r in _lines[1:]]
# THRUST_LBF[i][j]: Mach i, altitude j
THRUST_LBF = [[float(_lines[1 + j][1 + i]) for j in range(len(THRUST_H_FT))]
              for i in range(len(THRUST_MACH))]
