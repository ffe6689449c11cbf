#!/usr/bin/env bash
# Parse + build + render of one large mesh2, written as scene text, by
# vermeer and by POV-Ray 3.7 on the same machine in one run: wall-clock
# seconds and peak resident memory (GNU time).
#
#   bench/mesh2_vs_povray.sh [-b build] [-n triangles] [-s WxH]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"
triangles=1000000
size="320x240"
while getopts "b:n:s:" opt; do
  case "$opt" in
    b) build="$(cd "$OPTARG" && pwd)" ;;
    n) triangles="$OPTARG" ;;
    s) size="$OPTARG" ;;
    *) exit 2 ;;
  esac
done
work="$(mktemp -d /tmp/vermeer-mesh2-XXXXXX)"
trap 'rm -rf "$work"' EXIT
scene="$work/mesh2.pov"
# A bumpy sphere as a latitude/longitude grid of about $triangles triangles.
awk -v n="$triangles" 'BEGIN {
  pi = 3.141592653589793; rings = int(sqrt(n / 4)); seg = 2 * rings;
  print "#version 3.7;\nglobal_settings { assumed_gamma 1.0 }";
  print "camera { location <0, 0, -3> look_at 0 }\nlight_source { <-5, 5, -5> color rgb 1 }";
  printf "mesh2 {\n vertex_vectors { %d", (rings + 1) * seg;
  for (r = 0; r <= rings; r++) for (s = 0; s < seg; s++) {
    th = pi * r / rings; ph = 2 * pi * s / seg; rad = 1 + 0.05 * sin(7 * th) * cos(5 * ph);
    printf ",\n <%.7f, %.7f, %.7f>", rad * sin(th) * cos(ph), rad * cos(th), rad * sin(th) * sin(ph);
  }
  faces = 0;
  for (r = 0; r < rings; r++) for (s = 0; s < seg; s++) { if (r > 0) faces++; if (r < rings - 1) faces++; }
  printf "\n }\n face_indices { %d", faces;
  for (r = 0; r < rings; r++) for (s = 0; s < seg; s++) {
    a = r * seg + s; b = r * seg + (s + 1) % seg; c = a + seg; d = b + seg;
    if (r > 0) printf ",\n <%d, %d, %d>", a, b, c;
    if (r < rings - 1) printf ",\n <%d, %d, %d>", b, d, c;
  }
  print "\n }\n pigment { color rgb <0.8, 0.5, 0.3> }\n}";
}' > "$scene"
width="${size%x*}"; height="${size#*x}"
measure() {  # measure <label> <command...>: prints label, wall seconds, peak MB
  local label="$1"; shift
  /usr/bin/time -f "%e %M" -o "$work/time" "$@" > "$work/out.log" 2>&1 || { echo "$label failed:"; tail -5 "$work/out.log"; return; }
  read -r wall kb < "$work/time"
  printf "| %s | %s | %.0f |\n" "$label" "$wall" "$((kb / 1024))"
}
echo "mesh2 of $(grep -c '^ <[0-9-]*, [0-9-]*, [0-9-]*>' "$scene") triangles, $(du -h "$scene" | cut -f1) of text, ${size}"
echo "| renderer | wall (s) | peak memory (MB) |"
echo "|---|---:|---:|"
measure "POV-Ray 3.7" povray "+I$scene" "+O$work/pov.png" "+W$width" "+H$height" -D -GA
measure "vermeer" "$build/vermeer" "+I$scene" "+O$work/vm.png" "+W$width" "+H$height" -D
