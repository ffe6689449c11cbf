#!/usr/bin/env bash
# Rendering across processes: the same frame by one vermeer process and by
# mpirun with 1, 2 and 4 ranks (one render thread each, so a rank is one
# core's worth of work), interleaved in one run so machine load affects
# all alike; every image is checked to be the single process's, byte for
# byte. Also the per-unit cost of the queue: the scene rendered with the
# smallest tiles.
#
#   bench/cluster_speedup.sh [-b build] [-r repeats] [-s WxH] [scene.pov]
#
# Prints a Markdown table of median wall seconds and the speed-up against
# one rank.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"; repeats=3; size="320x240"
while getopts "b:r:s:" opt; do
  case "$opt" in b) build="$(cd "$OPTARG" && pwd)" ;; r) repeats="$OPTARG" ;; s) size="$OPTARG" ;; *) exit 2 ;; esac
done
shift $((OPTIND - 1))
scene="${1:-$root/examples/scenes/soft_shadows.pov}"
w="${size%x*}"; h="${size#*x}"
mpirun=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpirun+=(--allow-run-as-root)
work="$(mktemp -d /tmp/vermeer-cluster-bench-XXXXXX)"; trap 'rm -rf "$work"' EXIT
args=(+I"$scene" +W"$w" +H"$h" +A0.3 +WT1 +FN16 -D)

seconds() { /usr/bin/time -f "%e" "$@" 2>&1 >/dev/null | tail -1; }
median() { sort -g | awk '{ v[NR] = $1 } END { print v[int((NR + 1) / 2)] }'; }

declare -A times
"$build/vermeer" "${args[@]}" +O"$work/single.png" >/dev/null 2>&1
for ((i = 0; i < repeats; ++i)); do
  times[single]+="$(seconds "$build/vermeer" "${args[@]}" +O"$work/single.png")"$'\n'
  for n in 1 2 4; do
    times[$n]+="$(seconds "${mpirun[@]}" -np "$n" "$build/vermeer" "${args[@]}" +O"$work/np$n.png")"$'\n'
    cmp -s "$work/single.png" "$work/np$n.png" || { echo "np $n: the image differs from the single process's" >&2; exit 1; }
  done
done
base="$(printf '%s' "${times[1]}" | median)"
echo "| processes | wall s (median of $repeats) | speed-up against 1 rank |"
echo "|---|---:|---:|"
echo "| vermeer alone | $(printf '%s' "${times[single]}" | median) | |"
for n in 1 2 4; do
  t="$(printf '%s' "${times[$n]}" | median)"
  echo "| mpirun -np $n | $t | $(awk -v a="$base" -v b="$t" 'BEGIN { printf "%.2f", a / b }') |"
done
echo
echo "$(basename "$scene") at $size, +A0.3, one render thread per rank, $(nproc) cores; images identical to the single process's."
