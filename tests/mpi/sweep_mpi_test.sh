#!/usr/bin/env bash
# MPI sweep == threaded sweep, byte for byte (docs/SWEEPS.md, "MPI").
# Usage: sweep_mpi_test.sh STARLING_EXE SOURCE_DIR SCRATCH_DIR
# Runs a 2 x 2 x 3-seed sweep threaded (--jobs 2), then under mpirun with 3
# ranks (rank 0 coordinates, 2 workers with 1 thread each) and with 2 ranks
# (1 worker with 2 threads), and compares runs.csv and aggregate.csv.
set -euo pipefail
exe=$1 src=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir"
cat > "$dir/sweep.yaml" <<YAML
base: $src/scenarios/dynamic_threat.yaml
controllers: [starling, olfati_saber]
seeds: 3
grid:
  swarm.count: [4, 6]
set: {duration: 2}
YAML
mpirun=(mpirun --allow-run-as-root --oversubscribe)
"$exe" sweep "$dir/sweep.yaml" --out "$dir/threads" --jobs 2 --quiet --no-plots
"${mpirun[@]}" -n 3 "$exe" sweep "$dir/sweep.yaml" --out "$dir/mpi3" --quiet --no-plots
"${mpirun[@]}" -n 2 "$exe" sweep "$dir/sweep.yaml" --out "$dir/mpi2" --jobs 2 --quiet --no-plots
status=0
for run in mpi3 mpi2; do
  for f in runs.csv aggregate.csv; do
    if cmp -s "$dir/threads/$f" "$dir/$run/$f"; then echo "same: $run/$f"; else echo "DIFFERENT: $run/$f"; status=1; fi
  done
  # Rows were run by the worker ranks, never by rank 0.
  if grep -q ",rank 0$" "$dir/$run/timing.csv" || ! grep -q ",rank 1$" "$dir/$run/timing.csv"; then
    echo "unexpected workers in $run/timing.csv"; status=1
  fi
done
[ "$(wc -l < "$dir/mpi3/runs.csv")" -eq 13 ] || { echo "expected 12 rows"; status=1; }
exit $status
