#!/usr/bin/env bash
# The DOF sweep of docs/performance.md §11g: the whole 4 mm pull at mesh
# levels n = 4, 5, 6, 8, 12 (10k to 218k DOFs), on 1 and on 2 MPI ranks.
# Usage: sweep.sh RHIZO OUT [LEVEL ...]   (default levels: 4 5 6 8 12)
# Writes OUT/np1/nN and OUT/np2/nN (history.csv, summary.json, time.txt with
# /usr/bin/time's peak RSS of the largest rank); then plot_sweep.py OUT draws
# the chart and prints the table. Run it on a quiet machine: it is a timing.
set -euo pipefail
rhizo=$(realpath "$1")
out=$(realpath -m "$2")
shift 2
levels=("$@")
[ ${#levels[@]} -gt 0 ] || levels=(4 5 6 8 12)
cd "$(dirname "$0")"
for n in "${levels[@]}"; do
  for np in 1 2; do
    dir="$out/np$np/n$n"
    mkdir -p "$dir"
    echo "sweep: n = $n on $np rank(s) -> $dir"
    if [ "$np" -eq 1 ]; then
      launch=()
    else  # one BLAS thread per rank: the two ranks have the two cores
      launch=(mpirun --allow-run-as-root --oversubscribe -np "$np" -x OPENBLAS_NUM_THREADS=1)
    fi
    /usr/bin/time -f "%e s %M KB" -o "$dir/time.txt" \
      "${launch[@]}" "$rhizo" run pullout_3d.yaml --set "mesh.file=pullout_3d_n$n.geo" --out "$dir" > "$dir/log.txt" 2>&1
    tail -1 "$dir/log.txt"
  done
done
