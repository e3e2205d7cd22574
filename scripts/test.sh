#!/usr/bin/env bash
# scripts/test.sh [--quick]
#
# Installs what is needed, builds with warnings as errors (build/), runs the whole
# suite, then builds and runs it again under AddressSanitizer + UBSan with clang 14 (build-asan/;
# the whole-corpus accuracy tests, integration_tests, only in the release pass), then the
# background-job and session tests under ThreadSanitizer (build-tsan/), then every
# libFuzzer target for a short time, two at a time (scripts/fuzz.sh: the same build-asan/ tree,
# whose libraries are compiled once for both, with libFuzzer's coverage instrumentation).
# The sanitizer and fuzz builds are -O1 -g1 (line tables for the reports); the libraries are unity
# builds, the tests one file a TU with a precompiled gtest header.
# --quick stops after the release build and its tests (a few minutes).
# HDCG_SKIP_ASAN=1 skips the second pass, HDCG_SKIP_TSAN=1 the third, HDCG_SKIP_FUZZ=1 the fourth;
# HDCG_FUZZ_RUNS / HDCG_FUZZ_SECONDS set the executions (default 8,000, seed 1) and the cap in
# seconds (default 30) per fuzz target. Prints the time of every stage at the end.
set -euo pipefail
cd "$(dirname "$0")/.."
quick=0
for a in "$@"; do
  case "$a" in
    --quick) quick=1 ;;
    *) echo "test.sh: unknown argument '$a' (known: --quick)" >&2; exit 2 ;;
  esac
done
times=()
stage() {  # stage NAME COMMAND...: runs it and records its wall time
  local name=$1 t0=$SECONDS
  shift
  "$@"
  times+=("$(printf '%-22s %4d s' "$name" $((SECONDS - t0)))")
}
report() { printf 'test.sh: %s\n' "${times[@]}"; }
trap report EXIT
stage "packages" scripts/deps.sh
cmake --preset ci >/dev/null
stage "release build" cmake --build --preset ci
stage "release tests" ctest --preset ci -j2
[ $quick = 1 ] && exit 0
if [ "${HDCG_SKIP_ASAN:-0}" != 1 ]; then
  cmake --preset asan >/dev/null
  stage "asan build" cmake --build --preset asan
  ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 stage "asan tests" ctest --preset asan -j2
fi
if [ "${HDCG_SKIP_TSAN:-0}" != 1 ]; then
  cmake --preset tsan >/dev/null
  stage "tsan build" cmake --build --preset tsan
  TSAN_OPTIONS=halt_on_error=1 stage "tsan tests" ctest --preset tsan -j2
fi
if [ "${HDCG_SKIP_FUZZ:-0}" != 1 ]; then
  # Reproducible: 8,000 executions per target from seed 1 (capped at 30 s each).
  HDCG_FUZZ_JOBS=2 HDCG_FUZZ_PARALLEL=2 HDCG_FUZZ_RUNS=${HDCG_FUZZ_RUNS:-8000} stage "fuzz build and runs" scripts/fuzz.sh "${HDCG_FUZZ_SECONDS:-30}"
fi
