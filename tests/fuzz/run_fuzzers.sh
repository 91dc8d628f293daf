#!/usr/bin/env bash
# Builds the fuzz preset's libFuzzer targets (clang, ASan + UBSan) and runs each for SECONDS on
# its seed corpus, one after the other, niced. New inputs go to build/fuzz/corpus/NAME (the
# committed seeds in tests/data stay as they are); a crash stops the run with libFuzzer's report
# and leaves the input as build/fuzz/crash-NAME-*: add it to the seed corpus once fixed.
#   tests/fuzz/run_fuzzers.sh [SECONDS] [NAME...]   (make fuzz: 120 s each; make test: 5 s)
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-120}
shift || true
all=(c3024_frame color_config camera_config c3024_config motion_library marathon_params track
     urdf lcm_log image)
targets=("${@:-${all[@]}}")
if ! command -v clang++ >/dev/null; then
  echo "fuzz: clang++ not installed; the loaders' replay tests ran in the host suite"
  exit 0
fi
cmake --preset fuzz >/dev/null
cmake --build --preset fuzz -j "$(nproc)" --target "${targets[@]/%/_fuzz}"
corpus_of() {
  if [ "$1" = c3024_frame ]; then echo tests/data/hal/c3024_frame_corpus; else echo "tests/data/fuzz/$1"; fi
}
for t in "${targets[@]}"; do
  mkdir -p "build/fuzz/corpus/$t"
  echo "== $t: $seconds s"
  # -rss_limit_mb: ASan's shadow plus ODE's world; -timeout: a slow input is a finding.
  nice -n 10 "build/fuzz/tests/${t}_fuzz" -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=4096 -max_len=65536 -artifact_prefix="build/fuzz/crash-$t-" \
    -print_final_stats=1 "build/fuzz/corpus/$t" "$(corpus_of "$t")" 2>&1 |
    grep -E '^(#[0-9]+.*DONE|stat::number_of_executed_units|stat::new_units_added|==[0-9]+==|SUMMARY|.*runtime error)' || true
  if ls "build/fuzz/crash-$t-"* >/dev/null 2>&1; then
    echo "fuzz: $t found a crash: $(ls build/fuzz/crash-$t-*)"
    exit 1
  fi
done
echo "fuzz: ${#targets[@]} targets ran $seconds s each without a finding"
