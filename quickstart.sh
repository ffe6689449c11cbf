#!/usr/bin/env bash
# Vermeer's two quick-start commands (see README.md):
#
#   ./quickstart.sh render   install what is missing, build, render the showcase scene
#   ./quickstart.sh test     install what is missing, build, run the whole test suite
#
# Works on a fresh Debian 12 machine as root or with sudo. Installs only
# the Debian packages that are absent. JOBS sets build parallelism (default 2).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")"
mode="${1:-}"
case "$mode" in
  render|test) ;;
  *) echo "usage: $0 render|test" >&2; exit 2 ;;
esac

# Everything Vermeer builds and tests with, from Debian 12.
packages=(
  g++ cmake ninja-build pkg-config
  tao-pegtl-dev libglm-dev libopenimageio-dev openimageio-tools libembree-dev libtbb-dev
  libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev libopenmesh-dev libfreetype-dev libpng-dev
  povray povray-includes povray-examples
  libcgal-dev
  libopenmpi-dev openmpi-bin
)
# Only the test suite needs a browser (it opens the compare reports headless).
if [ "$mode" = test ]; then
  packages+=(chromium)
fi

missing=()
for p in "${packages[@]}"; do
  if [ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != "install ok installed" ]; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "Installing missing packages: ${missing[*]}"
  sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

jobs="${JOBS:-2}"
build="${BUILD_DIR:-build}"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build "$build" -j "$jobs"

if [ "$mode" = render ]; then
  "$build/vermeer" +Iexamples/scenes/showcase.pov +Oshowcase.png +W640 +H480 +A0.3 -D
  echo "Rendered showcase.png"
else
  ctest --test-dir "$build" --output-on-failure -j "$jobs"
fi
