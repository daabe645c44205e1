#!/usr/bin/env bash
# Sweeps under MPI (issue 19; BENCHMARKS.md "Sweeps under MPI"): cases per second of the
# 1,000-case brachistochrone sweep (x_f 5..15) on one thread, under mpirun -n 1, -n 2 and
# -n 3 (2 solving ranks), and on 2 threads; then MPI's own cost per case: 200 cases that
# fail at once (the whole pipeline: a case to a rank, the failed build, the result back,
# the SQLite write on rank 0) against --jobs 1, and 20,000 trivial cases through
# Batch::run_mpi_with (no solve, no file) on 1 and 2 ranks. The load average is printed
# beside each figure. Needs the release build with the feature:
#   cargo build --release --workspace --features dymos-cli/mpi --example batch_mpi_overhead
# then: bash benches/mpi/sweep_mpi.sh [cases, default 1000]
set -euo pipefail
cd "$(dirname "$0")/../.."
bin="${CARGO_TARGET_DIR:-$PWD/target}/release"
n="${1:-1000}"
dir=$(mktemp -d)
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# No binding to cores: on a shared machine a bound rank cannot move off a busy core.
mpi="mpirun --oversubscribe --bind-to none"
load() { cut -d' ' -f1-3 /proc/loadavg; }
# label, command...: prints cases per second from the sweep's own summary line.
row() {
    local label=$1; shift
    rm -f "$dir"/*.db "$dir"/*.csv
    local before; before=$(load)
    local line; line=$( (cd "$dir" && "$@") 2>/dev/null | grep "cases solved in" || true)
    local cases secs; cases=$(echo "$line" | awk '{print $1}'); secs=$(echo "$line" | awk '{print $5}')
    printf "| %s | %s | %s | %.1f | %s / %s |\n" "$label" "$cases" "$secs" \
        "$(echo "$cases / $secs" | bc -l)" "$before" "$(load)"
}
grid="x_f=5:15:$n"
echo "| run | cases | s | cases/s | load before / after |"
echo "|---|---:|---:|---:|---|"
row "--jobs 1" "$bin/dymos" sweep brachistochrone --grid "$grid" --out s.db --jobs 1 -q
row "mpirun -n 1 (threads, --jobs 1)" $mpi -n 1 "$bin/dymos" sweep brachistochrone --grid "$grid" --out s.db --jobs 1 -q
row "mpirun -n 2 (1 solving rank)" $mpi -n 2 "$bin/dymos" sweep brachistochrone --grid "$grid" --out s.db -q
row "mpirun -n 3 (2 solving ranks)" $mpi -n 3 "$bin/dymos" sweep brachistochrone --grid "$grid" --out s.db -q
row "--jobs 2" "$bin/dymos" sweep brachistochrone --grid "$grid" --out s.db --jobs 2 -q
# Cases that fail at once: a transcription that does not exist.
mkdir -p "$dir/in"
{ echo transcription; for _ in $(seq 2000); do echo nope; done; } > "$dir/in/bad-cases.csv"
row "2000 failing cases, --jobs 1" "$bin/dymos" sweep brachistochrone --cases in/bad-cases.csv --out bad.db --jobs 1 -q
row "2000 failing cases, mpirun -n 2" $mpi -n 2 "$bin/dymos" sweep brachistochrone --cases in/bad-cases.csv --out bad.db -q
echo
for r in 1 2 3; do
    echo "$($mpi -n $r "$bin/examples/batch_mpi_overhead" 20000) (load $(load))"
done
rm -rf "$dir"
