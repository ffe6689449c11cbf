#!/usr/bin/env bash
# Parse speed against POV-Ray 3.7 on the same machine: a 1,000,000-triangle
# mesh2 include and a macro-heavy scene (recursive macros, loops, vector
# functions). POV-Ray's own "Parse Time" (rendered at +W1 +H1 -F) against
# lang::load_scene (build/bench/bench_parse_file), medians of the repeats.
#
#   bench/parse_vs_povray.sh [-b build] [-r repeats]
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build"; repeats=3
while getopts "b:r:" opt; do
  case "$opt" in b) build="$(cd "$OPTARG" && pwd)" ;; r) repeats="$OPTARG" ;; *) exit 2 ;; esac
done
tool="$build/bench/bench_parse_file"
[ -x "$tool" ] || { echo "build bench_parse_file first" >&2; exit 1; }
command -v povray >/dev/null || { echo "povray is not installed" >&2; exit 1; }
work="$(mktemp -d /tmp/vermeer-parse-bench-XXXXXX)"; trap 'rm -rf "$work"' EXIT

# 708 x 708 vertices: 2 * 707 * 707 = 999,698 triangles.
awk 'BEGIN {
  n = 708; print "#declare Mesh = mesh2 {"; printf "vertex_vectors { %d", n * n
  for (j = 0; j < n; j++) for (i = 0; i < n; i++) printf ",\n<%g, %g, %g>", i / n, sin(i * 0.05) * cos(j * 0.05) * 0.1, j / n
  print "}"; printf "face_indices { %d", 2 * (n - 1) * (n - 1)
  for (j = 0; j < n - 1; j++) for (i = 0; i < n - 1; i++) {
    a = j * n + i; printf ",\n<%d, %d, %d>, <%d, %d, %d>", a, a + 1, a + n, a + 1, a + n + 1, a + n
  }
  print "}"; print "}"
}' > "$work/mesh1m.inc"
cat > "$work/mesh.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0.5, 2, -1> look_at <0.5, 0, 0.5> }
#include "mesh1m.inc"
object { Mesh pigment { rgb 1 } }
POV
cat > "$work/macros.pov" <<'POV'
#version 3.7;
global_settings { assumed_gamma 1 }
camera { location <0, 5, -20> look_at <0, 5, 0> }
// A binary tree of 2^16 branches by recursive macro calls.
#macro Branch(P, D, L)
  #if (L > 0)
    #local Q = P + D;
    sphere { Q, 0.05 * L }
    Branch(Q, vrotate(D, <25, 0, 15>) * 0.8, L - 1)
    Branch(Q, vrotate(D, <-25, 40, -15>) * 0.8, L - 1)
  #end
#end
Branch(<0, 0, 0>, y, 16)
// Loops of macro calls used as values.
#macro Wave(X, Z) (sin(X * 0.3) * cos(Z * 0.2) + 0.5 * sin(X * Z * 0.01)) #end
#declare Sum = 0;
#for (I, 0, 299)
  #for (J, 0, 299)
    #declare Sum = Sum + Wave(I, J);
  #end
#end
#debug concat("sum ", str(Sum, 0, 3), "\n")
POV

povray_parse() {  # prints POV-Ray's parse seconds for a scene
  (cd "$work" && povray "+I$1" +W1 +H1 -F -D 2>&1) | sed -n 's/.*Parse Time:.*(\([0-9.]*\) seconds).*/\1/p' | head -1
}
median() { sort -g | awk '{ a[NR] = $1 } END { print a[int((NR + 1) / 2)] }'; }

echo "| scene | POV-Ray 3.7 parse (s) | vermeer parse (s) | ratio |"
echo "| --- | --- | --- | --- |"
for scene in mesh.pov macros.pov; do
  p=$(for r in $(seq "$repeats"); do povray_parse "$scene"; done | median)
  v=$(cd "$work" && "$tool" -r "$repeats" "$scene" | awk '{ print $2 }')
  echo "| $scene | $p | $v | $(awk -v p="$p" -v v="$v" 'BEGIN { printf "%.1fx", p / v }') |"
done
