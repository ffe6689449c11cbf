#!/usr/bin/env bash
# Vermeer's two quick-start commands (see README.md):
#
#   ./quickstart.sh render   install what is missing, build, render the showcase scene
#   ./quickstart.sh test     install what is missing, build, run the whole test suite
#
# and two more that check Vermeer itself (issue #11's sanitizer and fuzzing
# jobs; docs/user-guide.md says how long they take):
#
#   ./quickstart.sh sanitize the whole suite built with AddressSanitizer and
#                            UndefinedBehaviorSanitizer (build dir build-sanitize)
#   ./quickstart.sh fuzz     the scene language's libFuzzer target (clang, build
#                            dir build-fuzz) for FUZZ_SECONDS (default 120) on
#                            POV-Ray's example scenes and tests/bad
#
# Works on a fresh Debian 12 machine as root or with sudo. Installs only
# the Debian packages that are absent. JOBS sets build parallelism (default 2).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")"
mode="${1:-}"
case "$mode" in
  render|test|sanitize|fuzz) ;;
  *) echo "usage: $0 render|test|sanitize|fuzz" >&2; exit 2 ;;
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
if [ "$mode" = test ] || [ "$mode" = sanitize ]; then
  packages+=(chromium)
fi
# libFuzzer comes with clang.
if [ "$mode" = fuzz ]; then
  packages+=(clang-14 libclang-rt-14-dev)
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
case "$mode" in
  render|test)
    build="${BUILD_DIR:-build}"
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
    cmake --build "$build" -j "$jobs"
    if [ "$mode" = render ]; then
      "$build/vermeer" +Iexamples/scenes/showcase.pov +Oshowcase.png +W640 +H480 +A0.3 -D
      echo "Rendered showcase.png"
    else
      ctest --test-dir "$build" --output-on-failure -j "$jobs"
    fi
    ;;
  sanitize)
    build="${BUILD_DIR:-build-sanitize}"
    cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DVERMEER_SANITIZE=ON -DVERMEER_BUILD_BENCHMARKS=OFF
    cmake --build "$build" -j "$jobs"
    # Every finding fails its test. Leaks inside Debian's uninstrumented
    # libraries are suppressed by name (tests/lsan-suppressions.txt), and one
    # false positive of GCC 12's AddressSanitizer (tests/asan-suppressions.txt).
    # allocator_may_return_null: a refused huge allocation is std::bad_alloc, as
    # without the sanitizer (the out-of-memory tests expect that message).
    export ASAN_OPTIONS="suppressions=$PWD/tests/asan-suppressions.txt:allocator_may_return_null=1:abort_on_error=0:detect_leaks=1:strict_string_checks=1:detect_stack_use_after_return=1"
    export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
    export LSAN_OPTIONS="suppressions=$PWD/tests/lsan-suppressions.txt:print_suppressions=0"
    ctest --test-dir "$build" --output-on-failure -j "$jobs"
    ;;
  fuzz)
    build="${BUILD_DIR:-build-fuzz}"
    cmake -S fuzz -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++-14
    cmake --build "$build" -j "$jobs"
    fuzz/run.sh "$build" "${FUZZ_SECONDS:-120}"
    ;;
esac
