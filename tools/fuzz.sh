#!/usr/bin/env bash
# Fuzzes the readers of user files with libFuzzer for a bounded time: the
# scenario loader, the playback CSV, episode record, sweep spec and expect
# block readers, the recorded-pedestrian and map.xml readers, sweep rows as
# report/merge/compare read them, and plugin planner declarations as the
# loader checks them (docs/hardening.md): `tools/fuzz.sh SECONDS` (total,
# split evenly between the targets; FUZZ_TARGETS="scenario playback" runs
# fewer). Builds an instrumented tree (clang, ASan + UBSan) in
# ${VOMCTS_FUZZ_BUILD_DIR:-build-fuzz}, seeds the corpora from the shipped
# scenarios, CSVs and fuzz/seeds, keeps the grown corpus there between runs,
# and writes crash inputs to <build>/crashes/. Exit 1 when a target found
# something. Runs niced on at most ${VOMCTS_JOBS:-2} build jobs and one
# fuzzing process.
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_TOTAL=${1:?usage: tools/fuzz.sh SECONDS}
[[ "$SECONDS_TOTAL" =~ ^[0-9]+$ ]] && ((SECONDS_TOTAL >= 2)) || { echo "fuzz.sh: SECONDS must be an integer >= 2" >&2; exit 2; }
BUILD=${VOMCTS_FUZZ_BUILD_DIR:-build-fuzz}
JOBS=${VOMCTS_JOBS:-2}

cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_C_COMPILER=clang \
  -DCMAKE_CXX_COMPILER=clang++ -DVOMCTS_FUZZ=ON -DVOMCTS_BUILD_RENDER=OFF -DBUILD_TESTING=OFF >/dev/null
nice cmake --build "$BUILD" -j"$JOBS" --target fuzz_scenario fuzz_playback fuzz_record fuzz_sweep_spec fuzz_expect \
  fuzz_recorded fuzz_rows fuzz_plugin_decl >/dev/null

# Seed corpora: every shipped scenario; every shipped CSV and the head of the
# reference's obstacle files when the paper folder sits beside the project.
ALL_TARGETS=(scenario playback record sweep_spec expect recorded rows plugin_decl)
TARGETS=(${FUZZ_TARGETS:-${ALL_TARGETS[@]}})
for t in "${TARGETS[@]}"; do mkdir -p "$BUILD/corpus/$t"; done
# Every target's seed folder, also when FUZZ_TARGETS names fewer (the copies below fill all),
# made afresh each run (a seed dropped from the list must not linger).
rm -rf "$BUILD/seed"
for t in "${ALL_TARGETS[@]}"; do mkdir -p "$BUILD/seed/$t"; done
mkdir -p "$BUILD/crashes"
find scenarios fuzz/regressions -name "*.yaml" -exec cp {} "$BUILD/seed/scenario/" \;
find scenarios fuzz/regressions -name "*.csv" -exec cp {} "$BUILD/seed/playback/" \;
find fuzz/seeds fuzz/regressions -name "*.json" -exec cp {} "$BUILD/seed/record/" \; 2>/dev/null || true
# Specs: the shipped ones with paths made relative to scenarios/; expect blocks:
# the shipped regression files (each holds one) and the hostile cases.
mkdir -p "$BUILD/seed/sweep_spec" "$BUILD/seed/expect"
for f in experiments/*.yaml tests/hostile/spec/*.yaml; do
  # Not the specs that load the shared data beside the project (fuzz_sweep_spec skips them).
  grep -q 'shared/' "$f" && continue
  sed -e 's#\.\./scenarios/##g; s#\.\./\.\./\.\./scenarios/##g' "$f" > "$BUILD/seed/sweep_spec/$(basename "$(dirname "$f")")_$(basename "$f")"
done
for f in scenarios/regression/*.yaml tests/hostile/expect/*.yaml; do
  awk '/^expect:/{on=1; next} on && /^[^ #-]/{on=0} on{sub(/^  /, ""); print}' "$f" > "$BUILD/seed/expect/$(basename "$f")"
done
# Recordings and maps: the first byte picks the reader (0 obsmat, 1 trajnet, 2 map.xml).
for f in tests/hostile/recorded/*.txt; do { printf '\0'; head -c 8000 "$f"; } >"$BUILD/seed/recorded/obsmat_$(basename "$f")"; done
for f in tests/hostile/recorded/*.ndjson; do { printf '\1'; head -c 8000 "$f"; } >"$BUILD/seed/recorded/trajnet_$(basename "$f")"; done
for f in tests/hostile/recorded/*.xml ../shared/datasets/*/*/map.xml; do
  [ -f "$f" ] && { printf '\2'; head -c 8000 "$f"; } >"$BUILD/seed/recorded/map_$(basename "$(dirname "$f")")_$(basename "$f")"
done
cp fuzz/seeds/rows/*.jsonl "$BUILD/seed/rows/"
# Declarations: name, doc, then (parameter name, type, default, doc) groups, each ended by NUL;
# the type's first byte mod 4 picks real (0), int (1), bool (2) or choice (3).
printf '%s\0' mine 'a planner' gain 0 1.5 'm, a gain' mode 3 fast 'fast|slow' >"$BUILD/seed/plugin_decl/two_params"
printf '%s\0' odd doc 'a=b c' 0 1 x >"$BUILD/seed/plugin_decl/bad_name"
for f in ../shared/paper/obstacles/obs_0[0-2].csv; do
  [ -f "$f" ] && head -n 200 "$f" > "$BUILD/seed/playback/head_$(basename "$f")"
done

runs=()
if [ -n "${FUZZ_RUNS:-}" ]; then
  [[ "$FUZZ_RUNS" =~ ^[0-9]+$ ]] || { echo "fuzz.sh: FUZZ_RUNS must be an integer" >&2; exit 2; }
  runs=(-runs="$FUZZ_RUNS")
fi
status=0
per_target=$((SECONDS_TOTAL / ${#TARGETS[@]}))
for target in "${TARGETS[@]}"; do
  log="$BUILD/fuzz_$target.log"
  before=$(ls "$BUILD/crashes" | wc -l)
  dict=()
  [ "$target" = scenario ] && dict=(-dict=fuzz/scenario.dict)
  [ "$target" = sweep_spec ] && dict=(-dict=fuzz/sweep.dict)
  [ "$target" = expect ] && dict=(-dict=fuzz/expect.dict)
  [ "$target" = rows ] && dict=(-dict=fuzz/rows.dict)
  start=$(date +%s)
  set +e
  nice "$BUILD/fuzz/fuzz_$target" "$BUILD/corpus/$target" "$BUILD/seed/$target" "${dict[@]}" "${runs[@]}" \
    -max_total_time="$per_target" -timeout=10 -rss_limit_mb=2048 -max_len=8192 \
    -artifact_prefix="$BUILD/crashes/$target-" -print_final_stats=1 >"$log" 2>&1
  rc=$?
  set -e
  elapsed=$(($(date +%s) - start))
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo 0)
  found=$(($(ls "$BUILD/crashes" | wc -l) - before))
  line="fuzz: $target: ${execs:-0} executions in ${elapsed} s, exit $rc, $found new crash inputs (log: $log)"
  echo "$line"
  echo "$(date -u +%FT%TZ) $line" >> "$BUILD/fuzz_history.txt"  # totals over runs
  if ((rc != 0 || found > 0)); then
    status=1
    grep -m3 -E 'ERROR|SUMMARY|invariant|==[0-9]+==' "$log" | sed 's/^/  /' || true
  fi
done
exit $status
