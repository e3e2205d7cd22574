#!/usr/bin/env bash
# scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]
#
# Builds the libFuzzer targets (preset fuzz = asan: clang 14, ASan + UBSan,
# build-asan/), gathers seed corpora into build-asan/corpus/<target>/ (from
# assets/, tests/data/ and, when present, ../shared/h2sl-corpus: copied into
# the build folder only, never into the repository), then runs each target for
# SECONDS_PER_TARGET (default 60), HDCG_FUZZ_PARALLEL at a time (default 1), niced. Prints the
# executions per target; exits non-zero when any target found a crash, leak,
# timeout or out-of-memory, whose input is kept in build-asan/crashes/<target>/.
# HDCG_FUZZ_RUNS=N makes a run reproducible: at most N executions per target from a fixed
# seed (HDCG_FUZZ_SEED, default 1), still capped by SECONDS_PER_TARGET; CI uses it so that a
# run that passed once passes again. See docs/fuzzing.md.
set -uo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
SECONDS_PER_TARGET=${1:-60}
shift || true
ALL_TARGETS=(fuzz_h2sl_xml fuzz_h2sl_world fuzz_h2sl_rules fuzz_h2sl_grammar fuzz_json fuzz_json_example fuzz_json_world
             fuzz_json_schema fuzz_json_model fuzz_json_grammar fuzz_ptb fuzz_parse fuzz_roundtrip_json fuzz_roundtrip_h2sl
             fuzz_journal fuzz_engine_ptb fuzz_parse_nbest fuzz_queue fuzz_kinds)
TARGETS=("$@")
[ ${#TARGETS[@]} -eq 0 ] && TARGETS=("${ALL_TARGETS[@]}")
for t in "${TARGETS[@]}"; do
  [[ " ${ALL_TARGETS[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target '$t' (known: ${ALL_TARGETS[*]})" >&2; exit 2; }
done

BUILD=$ROOT/build-asan  # the asan preset's tree: its test suite and these targets share one build
cmake --preset fuzz >/dev/null || exit 1
nice -n 10 cmake --build "$BUILD" -j"${HDCG_FUZZ_JOBS:-1}" --target fuzz_all || exit 1

# ---- Seeds ------------------------------------------------------------------
SHARED=$ROOT/../shared/h2sl-corpus
seed() {  # seed TARGET FILE...: copies files (named by their path, so no two collide)
  local t=$1
  shift
  mkdir -p "$BUILD/corpus/$t"
  for f in "$@"; do
    [ -f "$f" ] || continue
    local name=${f#"$ROOT"/}
    name=${name//\//_}
    name=${name//../up}
    cp -n "$f" "$BUILD/corpus/$t/seed_$name" 2>/dev/null || true
  done
}
shopt -s nullglob globstar
H2SL_EXAMPLES=()
H2SL_RULES=()
H2SL_GRAMMARS=()
if [ -d "$SHARED" ]; then
  H2SL_EXAMPLES=("$SHARED"/*/example_*.xml)
  H2SL_RULES=("$SHARED"/*/rule_examples/*.xml)
  H2SL_GRAMMARS=("$SHARED"/**/grammar*.xml)
else
  echo "fuzz.sh: ../shared/h2sl-corpus is absent: H2SL seeds come from tests/data only" >&2
fi
DATA_XML=("$ROOT"/tests/data/**/*.xml)
DATA_JSON=("$ROOT"/tests/data/**/*.json)
EXAMPLES_JSON=("$ROOT"/assets/corpus/*/*.json)
WORLDS_JSON=("$ROOT"/assets/corpus/**/worlds/*.json)
SCHEMAS_JSON=("$ROOT"/assets/schemas/*.json)

seed fuzz_h2sl_xml "${H2SL_EXAMPLES[@]}" "${DATA_XML[@]}"
seed fuzz_roundtrip_h2sl "${H2SL_EXAMPLES[@]}" "${DATA_XML[@]}"
seed fuzz_h2sl_world "${H2SL_EXAMPLES[@]:0:20}" "${DATA_XML[@]}"
seed fuzz_h2sl_rules "${H2SL_RULES[@]}" "${H2SL_EXAMPLES[@]:0:10}"
seed fuzz_h2sl_grammar "${H2SL_GRAMMARS[@]}" "${H2SL_EXAMPLES[@]:0:5}" "${DATA_XML[@]}" "${WORLDS_JSON[@]:0:2}"
seed fuzz_json "${EXAMPLES_JSON[@]:0:20}" "${WORLDS_JSON[@]}" "${SCHEMAS_JSON[@]}" "${DATA_JSON[@]}"
seed fuzz_json_example "${EXAMPLES_JSON[@]}" "${DATA_JSON[@]}"
seed fuzz_roundtrip_json "${EXAMPLES_JSON[@]}" "${DATA_JSON[@]}"
seed fuzz_json_world "${WORLDS_JSON[@]}"
seed fuzz_json_schema "${SCHEMAS_JSON[@]}"
seed fuzz_kinds "$ROOT"/tests/data/handwritten/*.tsv
# Models, grammars, PTB trees and sentences: made from the bundled corpus by a helper of the fuzz build.
"$BUILD/bin/hdcg_fuzz_seeds" "$BUILD/seeds" || exit 1
for t in fuzz_json_model fuzz_json_grammar fuzz_ptb fuzz_parse fuzz_journal fuzz_engine_ptb fuzz_parse_nbest; do
  seed "$t" "$BUILD"/seeds/$t/*
done
seed fuzz_json "$BUILD"/seeds/fuzz_json_model/* "$BUILD"/seeds/fuzz_json_grammar/*
# Inputs kept as regressions are seeds too.
for t in "${ALL_TARGETS[@]}"; do seed "$t" "$ROOT"/tests/data/fuzz/$t/*; done

# ---- Runs -------------------------------------------------------------------
max_len() {
  case $1 in
    fuzz_parse) echo 512 ;;
    fuzz_parse_nbest) echo 1024 ;;
    fuzz_ptb | fuzz_engine_ptb) echo 4096 ;;
    fuzz_json_model | fuzz_json_grammar | fuzz_json) echo 65536 ;;
    *) echo 16384 ;;
  esac
}
mkdir -p "$BUILD/logs"
# One target is one process on one core: HDCG_FUZZ_PARALLEL targets run at a time (default 1; test.sh
# uses 2 on the 2-core machine). The table is printed in the targets' order once all have run.
run_target() {  # run_target TARGET: runs it, writes its row to $BUILD/logs/TARGET.row, exits 1 on a finding
  local t=$1 log=$BUILD/logs/$1.log secs=$SECONDS_PER_TARGET rc execs per_s result kind
  mkdir -p "$BUILD/crashes/$t"
  # The engine and n-best targets run whole searches per input: half the time, and a quarter for the
  # n-best parser (a few inputs a second under ASan).
  case $t in
    fuzz_engine_ptb) secs=$(( (SECONDS_PER_TARGET + 1) / 2 )) ;;
    fuzz_parse_nbest) secs=$(( (SECONDS_PER_TARGET + 3) / 4 )) ;;
  esac
  ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
    nice -n 10 "$BUILD/bin/$t" -max_total_time="$secs" ${HDCG_FUZZ_RUNS:+-runs=$HDCG_FUZZ_RUNS -seed=${HDCG_FUZZ_SEED:-1}} \
    -timeout=10 -rss_limit_mb=2048 \
    -max_len="$(max_len "$t")" -print_final_stats=1 -artifact_prefix="$BUILD/crashes/$t/" \
    "$BUILD/corpus/$t" >"$log" 2>&1
  rc=$?
  execs=$(grep -oE 'stat::number_(of_)?executed_units: *[0-9]+' "$log" | grep -o '[0-9]*$' | tail -1)
  per_s=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' | tail -1)
  if [ $rc -eq 0 ]; then
    result=ok
  else
    kind=$(grep -m1 -oE 'ERROR: (AddressSanitizer|LeakSanitizer|UndefinedBehaviorSanitizer|libFuzzer): [a-z-]+[^ ]*' "$log")
    [ -z "$kind" ] && kind=$(grep -m1 -oE 'runtime error: .*|round-trip mismatch: .*' "$log")
    result="FOUND (${kind:-exit $rc}): $(ls -t "$BUILD/crashes/$t" | head -1) — see build-asan/logs/$t.log"
  fi
  printf '%-22s %12s %8s  %s\n' "$t" "${execs:-?}" "${per_s:-?}" "$result" > "$BUILD/logs/$t.row"
  [ $rc -eq 0 ]
}
PARALLEL=${HDCG_FUZZ_PARALLEL:-1}
status=0
pids=()
for t in "${TARGETS[@]}"; do
  run_target "$t" &
  pids+=($!)
  if [ ${#pids[@]} -ge "$PARALLEL" ]; then
    wait "${pids[0]}" || status=1
    pids=("${pids[@]:1}")
  fi
done
for p in "${pids[@]}"; do wait "$p" || status=1; done
printf '\n%-22s %12s %8s  %s\n' target executions exec/s result
for t in "${TARGETS[@]}"; do cat "$BUILD/logs/$t.row"; done
exit $status
