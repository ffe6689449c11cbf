#!/usr/bin/env bash
# Whole-render timings: vermeer against POV-Ray 3.7 on the same scenes, the
# same size and antialiasing, on the same machine, interleaved in one run so
# that load on a shared machine affects both alike.
#
#   bench/render_vs_povray.sh [-b build] [-r repeats] [-s WxH] [-a "+A0.3"] [scene.pov ...]
#
# Default scenes: tests/scenes/*.pov and examples/scenes/*.pov. Prints a
# Markdown table of median wall-clock seconds (the time a user waits,
# start-up included) and CPU seconds, and the ratio POV-Ray / vermeer
# (above 1: vermeer is faster), and the machine's load average before and
# after the run (a shared machine's other work slows both renderers alike,
# but it should be stated with the figures).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"
repeats=5
size="640x480"
aa=""
while getopts "b:r:s:a:" opt; do
  case "$opt" in
    b) build="$(cd "$OPTARG" && pwd)" ;;
    r) repeats="$OPTARG" ;;
    s) size="$OPTARG" ;;
    a) aa="$OPTARG" ;;
    *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
scenes=("$@")
if [ ${#scenes[@]} -eq 0 ]; then scenes=("$root"/tests/scenes/*.pov "$root"/examples/scenes/*.pov); fi
width="${size%x*}"
height="${size#*x}"
vermeer="$build/vermeer"
[ -x "$vermeer" ] || { echo "no vermeer at $vermeer; build first" >&2; exit 1; }
command -v povray >/dev/null || { echo "povray is not installed" >&2; exit 1; }

work="$(mktemp -d /tmp/vermeer-bench-XXXXXX)"
trap 'rm -rf "$work"' EXIT

# time_one <renderer> <scene>: prints "wall cpu" in seconds.
time_one() {
  local renderer="$1" scene="$2" out
  local args=("+I$(basename "$scene")" "+W$width" "+H$height" -D +FN)
  [ -n "$aa" ] && args+=($aa)
  TIMEFORMAT="%R %U %S"
  out=$( { time (cd "$work" && "$renderer" "${args[@]}" "+O$work/out.png" >/dev/null 2>&1) ; } 2>&1 )
  awk '{ printf "%.4f %.4f\n", $1, $2 + $3 }' <<<"$out"
}

median() { sort -g | awk '{ v[NR] = $1 } END { if (NR % 2) print v[(NR + 1) / 2]; else print (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }

load_before="$(cut -d' ' -f1-3 /proc/loadavg)"
echo "| scene | POV-Ray wall s | vermeer wall s | wall ratio | POV-Ray CPU s | vermeer CPU s | CPU ratio |"
echo "|---|---:|---:|---:|---:|---:|---:|"
for scene in "${scenes[@]}"; do
  cp "$scene" "$work/"
  : >"$work/pov.times"
  : >"$work/ver.times"
  for _ in $(seq "$repeats"); do
    time_one povray "$scene" >>"$work/pov.times"
    time_one "$vermeer" "$scene" >>"$work/ver.times"
  done
  pw=$(cut -d' ' -f1 "$work/pov.times" | median)
  vw=$(cut -d' ' -f1 "$work/ver.times" | median)
  pc=$(cut -d' ' -f2 "$work/pov.times" | median)
  vc=$(cut -d' ' -f2 "$work/ver.times" | median)
  awk -v n="$(basename "$scene" .pov)" -v pw="$pw" -v vw="$vw" -v pc="$pc" -v vc="$vc" \
    'BEGIN { printf "| %s | %.3f | %.3f | %.2f | %.3f | %.3f | %.2f |\n", n, pw, vw, (vw > 0 ? pw / vw : 0), pc, vc, (vc > 0 ? pc / vc : 0) }'
done
echo
echo "Size ${width}x${height}${aa:+, $aa}; median of $repeats interleaved runs; $(nproc) cores; $(date -u +%Y-%m-%d\ %H:%M) UTC;"
echo "load average (1, 5, 15 min) $load_before before, $(cut -d' ' -f1-3 /proc/loadavg) after."
