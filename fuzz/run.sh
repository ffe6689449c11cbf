#!/bin/bash
# fuzz/run.sh BUILD_DIR SECONDS: fuzz the language, seeded from POV-Ray's
# example scenes (Debian's povray-examples) and tests/bad. SECONDS counts
# from the start, and libFuzzer runs every seed before it mutates any: the
# 396 example scenes take about 3.5 CPU-minutes under the sanitizers.
# FUZZ_SEED_SIZE (find's -size, default 64k) seeds only the scenes below
# that size: CI uses 2k (44 scenes), so its minutes go to mutation; the
# sanitizer job loads every example scene anyway (Corpus tests).
set -e
build=${1:-build-fuzz}; seconds=${2:-300}
corpus=$build/corpus; mkdir -p "$corpus" "$build/crashes" /tmp/vermeer-fuzz-out
if [ -z "$(ls -A "$corpus")" ]; then
  find /usr/share/doc/povray/examples -name '*.pov' -size -"${FUZZ_SEED_SIZE:-64k}" -exec cp {} "$corpus/" \; 2>/dev/null || true
fi
# The malformed scenes of tests/bad are seeds too (they reach the error paths).
cp tests/bad/*.pov "$corpus/" 2>/dev/null || true
exec "$build/fuzz_lang" "$corpus" -max_total_time="$seconds" -max_len=65536 -timeout=20 -rss_limit_mb=4096 \
  -artifact_prefix="$build/crashes/" -dict=fuzz/pov.dict
