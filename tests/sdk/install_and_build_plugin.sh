#!/usr/bin/env bash
# The out-of-tree plugin path a user takes, end to end: install Vermeer to
# a fresh prefix, build examples/plugins/sphereflake against the installed
# SDK (find_package(vermeer)), and render a scene that uses its keyword.
#
#   install_and_build_plugin.sh <build dir> <source dir>
set -euo pipefail
build="$1"
source="$2"
work="$(mktemp -d /tmp/vermeer-sdk-test-XXXXXX)"
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$work/prefix" >"$work/install.log" || { cat "$work/install.log"; fail "install"; }
[ -f "$work/prefix/include/vermeer/plugin.hpp" ] || fail "SDK headers not installed"
[ -x "$work/prefix/bin/vermeer" ] || fail "vermeer not installed"

cmake -S "$source/examples/plugins/sphereflake" -B "$work/flake" -G Ninja \
  -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log" 2>&1 || { cat "$work/configure.log"; fail "configure"; }
cmake --build "$work/flake" >"$work/build.log" 2>&1 || { cat "$work/build.log"; fail "build"; }
[ -f "$work/flake/sphereflake.so" ] || fail "no sphereflake.so"

export VERMEER_PLUGIN_PATH="$work/flake"
listing="$("$work/prefix/bin/vermeer" plugins)"
grep -q "primitive sphereflake" <<<"$listing" || fail "vermeer plugins does not list sphereflake: $listing"
grep -q "file: $work/flake/sphereflake.so" <<<"$listing" || fail "sphereflake listed from the wrong file: $listing"
grep -q "primitive sphere:" <<<"$listing" || fail "the installed built-in plugins did not load: $listing"

scene() {
  cat >"$work/flake$1.pov" <<POV
camera { location <0, 1, -4> look_at 0 }
light_source { <2, 4, -3> color rgb 1 }
sphereflake { <0, 0, 0>, 1 depth $1 pigment { color rgb <1, 0.8, 0.6> } }
POV
  (cd "$work" && "$work/prefix/bin/vermeer" "+Iflake$1.pov" "+Oflake$1.png" +W64 +H48 -D --quiet 2>"$work/render$1.log") ||
    { cat "$work/render$1.log"; fail "render at depth $1"; }
  [ -s "$work/flake$1.png" ] || fail "no image at depth $1"
}
scene 0
scene 2
# Depth 2 adds child spheres around the depth-0 sphere: the images differ.
if cmp -s "$work/flake0.png" "$work/flake2.png"; then fail "depth 0 and depth 2 rendered the same image"; fi

# The plugin's own parameter checks reach the user with the scene position.
cat >"$work/bad.pov" <<'POV'
sphereflake { <0, 0, 0>, 1
  depth 12 }
POV
set +e
(cd "$work" && "$work/prefix/bin/vermeer" +Ibad.pov +W8 +H8 -D 2>"$work/bad.log")
status=$?
set -e
[ "$status" -eq 1 ] || fail "bad depth: exit $status, expected 1"
grep -q "bad.pov:2:3: error: sphereflake: depth must be between 0 and 8" "$work/bad.log" ||
  fail "bad depth message: $(cat "$work/bad.log")"
echo "1 passed, 0 failed"
