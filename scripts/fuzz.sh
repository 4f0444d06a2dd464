#!/usr/bin/env bash
# Fuzzes what reads a user's file and what is made from it (tests/fuzz/input_fuzz.cpp: the BVH,
# ASF, AMC and labels readers, clips in the take's own format, the BVH writer, the pipeline on
# short motions) with libFuzzer under ASan and UBSan, for SECONDS (default 300). Needs clang
# (apt install clang). Not part of `npm test`: a fuzzer's run is open-ended.
#
#   bash scripts/fuzz.sh [SECONDS]
#
# Seeds are made from the project's own files (tests/native/fixtures, a synthetic sample cut
# to 200 frames); the corpus grows in build/fuzz/corpus, and any input that breaks a promise is
# kept in build/fuzz/findings (replay: build/fuzz/motionseg_fuzz FILE).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-300}
jobs=$(nproc 2>/dev/null || echo 2)

cmake -S . -B build/native -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build/native -j"$jobs" --target motionseg
cmake -S . -B build/fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ \
  -DMOTIONSEG_FUZZ=ON >/dev/null
cmake --build build/fuzz -j"$jobs"

seeds=build/fuzz/seeds
mkdir -p "$seeds" build/fuzz/corpus build/fuzz/findings
# The target's first byte says what follows: 0 BVH, 1 AMC for fixtures/tiny.asf, 2 ASF, 3 CSV,
# 4 AMC for fixtures/limbs.asf.
seed() { { printf "\\$(printf %03o "$1")"; cat "$2"; } > "$seeds/$3"; }
fixtures=tests/native/fixtures
seed 0 $fixtures/tiny_arm.bvh tiny_arm.bvh
seed 0 $fixtures/bad_values.bvh bad_values.bvh
seed 1 $fixtures/tiny.amc tiny.amc
seed 2 $fixtures/tiny.asf tiny.asf
seed 4 $fixtures/limbs.amc limbs.amc
sed 's/$/\r/' $fixtures/tiny.amc > build/fuzz/tiny_crlf.amc && seed 1 build/fuzz/tiny_crlf.amc tiny_crlf.amc

build/native/motionseg synth --out build/fuzz/synth.bvh --labels build/fuzz/synth.csv --frames 1200 >/dev/null
awk '/^Frames:/ { print "Frames: 200"; next } /^Frame Time:/ { print; body = 1; next }
     body && ++n > 200 { exit } { print }' build/fuzz/synth.bvh > build/fuzz/synth_200.bvh
seed 0 build/fuzz/synth_200.bvh synth_200.bvh
# The same frames 0.4 s apart: an 80 s take, segmented in linked windows.
sed 's/^Frame Time:.*/Frame Time: 0.4/' build/fuzz/synth_200.bvh > build/fuzz/synth_200_slow.bvh
seed 0 build/fuzz/synth_200_slow.bvh synth_200_slow.bvh
seed 3 build/fuzz/synth.csv synth.csv

build/fuzz/motionseg_fuzz build/fuzz/corpus "$seeds" -max_total_time="$seconds" -timeout=20 \
  -rss_limit_mb=2048 -max_len=300000 -artifact_prefix=build/fuzz/findings/ -print_final_stats=1
