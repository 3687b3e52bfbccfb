#!/usr/bin/env bash
# The benchmark matrix (README "Performance", docs/performance.md): bench_scenes on
#   glass    cases/glass_rod_pair.toml (Δ = 0.1 mm, 100 000 particles, JH-2, MUSCL)
#   bc4      cases/bc4.toml (Δ = 10 µm, 20 000 particles)
#   elastic  the elastic collision at N = 1e4, 3e4, 1e5, 3e5, 1e6
# each at 1 and 2 threads, one configuration per process (so the peak-RSS column is valid for
# every row), into figures/benchmarks.csv; then prints the CSV as a markdown table.
#
#   bash tests/benchmarks/run_benchmarks.sh [--build DIR] [--steps S] [--warmup W] [--out FILE]
#                                           [--scenes "glass bc4 elastic"] [--sizes "1e4 ..."]
#                                           [--threads "1 2"] [--repeat R]
#
# Defaults: --build build, --steps 20, --warmup 3, --out figures/benchmarks.csv (rewritten),
# --repeat 1. With --repeat R the whole matrix runs R times in turn (so a slow spell of a shared
# or clock-varying machine does not fall on every run of one row) and the CSV keeps, per
# configuration, the run with the highest rate; the table also shows the slowest.
# Run it on a quiet machine: the numbers are wall-clock throughput. OMP_WAIT_POLICY is left
# as the caller sets it (set OMP_WAIT_POLICY=passive on a shared machine, see README).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="$root/build"
steps=20
warmup=3
out="$root/figures/benchmarks.csv"
scenes="glass bc4 elastic"
sizes="1e4 3e4 1e5 3e5 1e6"
threads="1 2"

while [[ $# -gt 0 ]]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --steps) steps="$2"; shift 2 ;;
    --warmup) warmup="$2"; shift 2 ;;
    --repeat) repeat="$2"; shift 2 ;;
    --out) out="$2"; shift 2 ;;
    --scenes) scenes="$2"; shift 2 ;;
    --sizes) sizes="$2"; shift 2 ;;
    --threads) threads="$2"; shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "run_benchmarks.sh: unknown argument $1" >&2; exit 2 ;;
  esac
done

bench="$build/tests/benchmarks/bench_scenes"
if [[ ! -x "$bench" ]]; then
  echo "run_benchmarks.sh: $bench not found; build first (cmake --build $build --target bench_scenes)" >&2
  exit 2
fi
if ! [[ "$repeat" =~ ^[1-9][0-9]*$ ]]; then
  echo "run_benchmarks.sh: --repeat $repeat: expected a positive whole number" >&2
  exit 2
fi
mkdir -p "$(dirname "$out")"
all="$(mktemp)"
trap 'rm -f "$all"' EXIT
: > "$all"   # every run; bench_scenes writes the header into the empty file

run() {  # one configuration per process
  echo "+ bench_scenes $*" >&2
  "$bench" --steps "$steps" --warmup "$warmup" --csv "$all" --cases "$root/cases" "$@" >&2
}

for ((r = 1; r <= repeat; r++)); do
  for t in $threads; do
    for s in $scenes; do
      if [[ "$s" == elastic ]]; then
        for n in $sizes; do run --scene elastic --particles "$n" --threads "$t"; done
      else
        run --scene "$s" --threads "$t"
      fi
    done
  done
done

# Per configuration (scene, particles, threads) the fastest run, in the order first run; the
# slowest rate of each goes to the table only.
awk -F, 'NR == 1 { print; next }
         { k = $1 FS $2 FS $3
           if (!(k in best)) { order[++n] = k; best[k] = $0; rate[k] = $6; slow[k] = $6 }
           else { if ($6 > rate[k]) { best[k] = $0; rate[k] = $6 } if ($6 < slow[k]) slow[k] = $6 } }
         END { for (i = 1; i <= n; ++i) print best[order[i]] > "/dev/stdout"
               for (i = 1; i <= n; ++i) print order[i] FS slow[order[i]] > "/dev/stderr" }' \
    "$all" > "$out" 2> "$all.slow"

# The markdown table (M = 1e6 particle-steps per second; bytes per particle: the store's own
# arrays, and the peak-RSS growth of the process over building and running the scene).
echo
echo "| scene | particles | threads | steps | seconds | particle-steps/s (best of $repeat) | slowest | store bytes/particle | peak RSS bytes/particle |"
echo "|---|---|---|---|---|---|---|---|---|"
awk -F, 'FNR == NR { slow[$1 FS $2 FS $3] = $4; next }
         FNR > 1 { printf "| %s | %d | %d | %d | %.2f | %.3f M | %.3f M | %.0f | %.0f |\n", $1, $2, $3, $4, $5, $6 / 1e6,
                   slow[$1 FS $2 FS $3] / 1e6, $7, $8 }' "$all.slow" "$out"
rm -f "$all.slow"
echo
echo "wrote $out" >&2
