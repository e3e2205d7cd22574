#!/usr/bin/env bash
# Installs what is needed, builds with warnings as errors (build/), runs the whole
# suite, then builds and runs it again under AddressSanitizer + UBSan (build-asan/),
# then the background-job and session tests under ThreadSanitizer (build-tsan/).
# then every libFuzzer target for a short time (scripts/fuzz.sh, clang 14, build-fuzz/).
# HDCG_SKIP_ASAN=1 skips the second pass, HDCG_SKIP_TSAN=1 the third, HDCG_SKIP_FUZZ=1 the fourth;
# HDCG_FUZZ_RUNS / HDCG_FUZZ_SECONDS set the executions (default 20,000, seed 1) and the cap in
# seconds (default 30) per fuzz target.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/deps.sh
cmake --preset ci >/dev/null
cmake --build --preset ci
ctest --preset ci -j2
if [ "${HDCG_SKIP_ASAN:-0}" != 1 ]; then
  cmake --preset asan >/dev/null
  cmake --build --preset asan
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --preset asan -j2
fi
if [ "${HDCG_SKIP_TSAN:-0}" != 1 ]; then
  cmake --preset tsan >/dev/null
  cmake --build --preset tsan
  TSAN_OPTIONS=halt_on_error=1 ctest --preset tsan -j2
fi
if [ "${HDCG_SKIP_FUZZ:-0}" != 1 ]; then
  # Reproducible: 20,000 executions per target from seed 1 (capped at 30 s each).
  HDCG_FUZZ_JOBS=2 HDCG_FUZZ_RUNS=${HDCG_FUZZ_RUNS:-20000} scripts/fuzz.sh "${HDCG_FUZZ_SECONDS:-30}"
fi
