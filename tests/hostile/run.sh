#!/usr/bin/env bash
# The hostile-input suite (docs/hardening.md, "Hostile inputs"): every case
# file here goes through every command that reads its kind of file, under a
# 2 GB address-space limit and a 20 s time limit. Each run must exit 1 or 2
# (not a signal, not 0), print exactly one line to stderr,
# "vomcts: error: FILE:LINE:COL: ..." for YAML cases, containing the text
# the case's "# expect:" line gives, and leave its working folder as it was
# (a pre-existing file and a hard-linked pair there keep content, mode and
# links; nothing new appears).
#
#   tests/hostile/run.sh build/tools/vomcts [PLUGIN_DIR EXAMPLE_PLUGIN]
#
# PLUGIN_DIR holds the test plugins (tests/plugin/plugins/bad_plugins.cpp,
# built as libbad_plugin_KIND.so) and EXAMPLE_PLUGIN is the SDK example's:
# with them the plugin and sweep-failure cases run too (ctest passes both).
#
# Kinds (folder): scenario/ and expect/ (check, run, render, test),
# placement/ (check, run, render: errors when a seed places the obstacles),
# spec/ (sweep --dry-run), record/ (replay, export-obstacles: each NAME.json
# has NAME.expect, one "COMMAND: TEXT" line per command that must refuse it).
# Output-safety cases follow, then budget/ (specs at the limits that must plan
# within the memory budget).
set -u
VOMCTS=$(realpath "$1")
PLUGINS=${2:+$(realpath "$2")}
EXAMPLE_PLUGIN=${3:+$(realpath "$3")}
SRC=$(cd "$(dirname "$0")" && pwd)
TMP=$(mktemp -d)
trap 'chmod -R u+w "$TMP" 2>/dev/null; rm -rf "$TMP"' EXIT
# The cases run from a copy, beside which the one generated input lives: a
# playback CSV above the size limit, sparse (no disk, no time).
HERE="$TMP/cases/tests/hostile"
mkdir -p "$HERE" && cp -r "$SRC"/. "$HERE"/ && ln -s "$SRC/../../scenarios" "$TMP/cases/scenarios"
ln -s "$SRC/../../experiments" "$TMP/cases/experiments"
truncate -s 600M "$HERE/playback/huge_sparse.csv"
# Inputs too large to keep in the repository, made here: 100,001 pedestrians
# of one row each (2 MB), a map.xml of 10,001 walls (0.4 MB).
awk 'BEGIN { for (i = 1; i <= 100001; ++i) printf "0 %d 5 0 5 0 0 0\n", i }' >"$HERE/recorded/many_ids.txt"
awk 'BEGIN { print "<Map>"; for (i = 1; i <= 10001; ++i) printf "<Line x1=\"1\" y1=\"%g\" x2=\"2\" y2=\"%g\"/>\n", i * 1e-4, i * 1e-4; print "</Map>" }' \
  >"$HERE/recorded/map_many_lines.xml"
W="$TMP/work"
mkdir -p "$W"
echo keep >"$W/keep.txt" && chmod 0640 "$W/keep.txt"
echo pair >"$W/pair_a" && ln "$W/pair_a" "$W/pair_b"
failures=0
runs=0

# Names, modes, link counts, sizes and content of everything under $W.
snapshot() {
  (cd "$W" && find . -printf '%p %m %n %s %y\n' | sort && find . -type f -exec sha256sum {} + | sort)
}

# The memory limit (2 GiB of address space). A sanitizer build reserves
# terabytes of shadow address space at start, so there the limit is lifted
# (VOMCTS_HOSTILE_NO_VLIMIT=1, set by CMake when VOMCTS_SANITIZE is on): the
# normal build checks the budget, the sanitized one checks memory safety.
VLIMIT_KB=2097152
[ "${VOMCTS_HOSTILE_NO_VLIMIT:-0}" = 1 ] && VLIMIT_KB=unlimited

fail() {
  echo "FAIL $*"
  failures=$((failures + 1))
}

# expect_error NAME FRAGMENT LINE_RE CMD...: one run of CMD (cwd $W).
expect_error() {
  local name=$1 fragment=$2 line_re=$3
  shift 3
  runs=$((runs + 1))
  local before after rc err lines
  before=$(snapshot)
  (cd "$W" && ulimit -v "$VLIMIT_KB" && exec timeout -s KILL 20 "$VOMCTS" "$@") \
    >"$TMP/stdout" 2>"$TMP/stderr"
  rc=$?
  if [ "$1" = test ] && [ ! -s "$TMP/stderr" ]; then
    # `test` reports a case's error on its FAIL line (stdout), as "error: FILE:LINE:COL: ...".
    grep -o "error: .*" "$TMP/stdout" | sed 's/^/vomcts: /' >"$TMP/stderr"
  fi
  err=$(cat "$TMP/stderr")
  lines=$(wc -l <"$TMP/stderr")
  after=$(snapshot)
  if [ $rc -ne 1 ] && [ $rc -ne 2 ]; then
    fail "$name: $*: exit $rc (want 1 or 2; 137 = killed by the time limit or a signal)"
    head -c 300 "$TMP/stderr"
    return
  fi
  if [ "$lines" -ne 1 ]; then
    fail "$name: $*: $lines lines on stderr (want one)"
    head -c 300 "$TMP/stderr"
    return
  fi
  if ! grep -Eq "^vomcts: error: $line_re" "$TMP/stderr"; then
    fail "$name: $*: message not in the form '$line_re': $err"
    return
  fi
  if ! grep -Fq -- "$fragment" "$TMP/stderr"; then
    fail "$name: $*: message lacks '$fragment': $err"
    return
  fi
  if [ "$before" != "$after" ]; then
    fail "$name: $*: the working folder changed:"
    diff <(echo "$before") <(echo "$after") | head -10
  fi
}

# The "# expect: TEXT" line of a case file.
fragment_of() { sed -n 's/^# expect: //p' "$1" | head -1; }
# FILE:LINE:COL: of a YAML case.
yaml_at() { echo "$(printf '%s' "$1" | sed 's/[.[\*^$()+?{|]/\\&/g'):[0-9]+:[0-9]+: "; }

for f in "$HERE"/scenario/*.yaml "$HERE"/expect/*.yaml; do
  [ -e "$f" ] || continue
  name=$(basename "$(dirname "$f")")/$(basename "$f")
  frag=$(fragment_of "$f")
  at=$(yaml_at "$f")
  expect_error "$name" "$frag" "$at" check "$f"
  expect_error "$name" "$frag" "$at" run "$f" --planner stop --max-steps 2
  expect_error "$name" "$frag" "$at" render "$f" --png out.png
  expect_error "$name" "$frag" "$at" test "$f"
done
# Scenarios that load but whose obstacles cannot be placed: the error comes
# when a seed places them (check, run, render; `test` runs only expect: cases).
for f in "$HERE"/placement/*.yaml; do
  [ -e "$f" ] || continue
  name=placement/$(basename "$f")
  frag=$(fragment_of "$f")
  at=$(yaml_at "$f")
  expect_error "$name" "$frag" "$at" check "$f"
  expect_error "$name" "$frag" "$at" run "$f" --planner stop --max-steps 2
  expect_error "$name" "$frag" "$at" render "$f" --png out.png
done
for f in "$HERE"/spec/*.yaml; do
  [ -e "$f" ] || continue
  name=spec/$(basename "$f")
  expect_error "$name" "$(fragment_of "$f")" "$(yaml_at "$f")" sweep "$f" --out out --dry-run
done

for f in "$HERE"/record/*.json; do
  [ -e "$f" ] || continue
  name=record/$(basename "$f")
  at="$(printf '%s' "$f" | sed 's/[.[\*^$()+?{|]/\\&/g'): "
  while IFS= read -r line; do
    case "$line" in
      "replay: "*) expect_error "$name" "${line#replay: }" "$at" replay "$f" --gif out.gif ;;
      "export-obstacles: "*) expect_error "$name" "${line#export-obstacles: }" "$at" export-obstacles "$f" --csv out.csv ;;
      *) fail "$name: bad line in $(basename "${f%.json}").expect: $line" ;;
    esac
  done <"${f%.json}.expect"
done

# ---- Output safety: outputs that are inputs, empty paths, failures ----------
S="$HERE/../../scenarios/regression/head_on.yaml"
cp "$S" "$W/s.yaml" && chmod 0600 "$W/s.yaml"
ln -s s.yaml "$W/s_link.yaml"
"$VOMCTS" run "$W/s.yaml" --planner stop --max-steps 2 --out "$W/r.json" >/dev/null
mkdir -p "$W/fr/frame_00002.png"  # a folder where a frame file must go
for out in s.yaml ./s.yaml s_link.yaml; do
  expect_error "run --out input" "is the input" "--out " run s.yaml --planner stop --out "$out"
  expect_error "run --gif input" "is the input" "--gif " run s.yaml --planner stop --gif "$out"
  expect_error "render --png input" "is the input" "--png " render s.yaml --png "$out"
done
expect_error "replay --gif input" "is the input" "--gif " replay r.json --gif r.json
expect_error "gif = frames" "name the same file" "--gif " run s.yaml --planner stop --gif x --frames x
expect_error "failed frames keep --out" "frame_00002.png" "" \
  run s.yaml --planner straight --out r.json --frames fr
for opt in --out --gif --frames; do
  expect_error "empty $opt" "empty path" "" run s.yaml --planner stop "$opt" ""
done
expect_error "empty --png" "empty path" "" render s.yaml --png ""
expect_error "empty sweep --out" "empty path" "" sweep "$HERE/../../experiments/smoke.yaml" --out "" --dry-run
cp "$S" "$W/ro.yaml" && chmod 0444 "$W/ro.yaml"
expect_error "--update read-only" "not writable" "" test ro.yaml --update
ln "$W/s.yaml" "$W/s_hard.yaml"
expect_error "--update hard link" "hard links" "" test s_hard.yaml --update
expect_error "--out hard link" "hard links" "" run s.yaml --planner stop --out pair_a
# Sweep folders: row errors name the file and the row; nothing is written.
mkdir -p "$W/badrun"
printf '{"key":"s/p/-/1","scenario":"s","planner":"p","outcome":"bogus","steps":1}\n' >"$W/badrun/episodes.jsonl"
expect_error "report bad row" "badrun/episodes.jsonl: row 1 (s/p/-/1): unknown outcome 'bogus'" "" \
  report --no-figures badrun
expect_error "compare bad row" "badrun/episodes.jsonl: row 1 (s/p/-/1): expected" "" \
  compare badrun --baseline p --against q
# Rows a sweep resumes from (streamed, sweep/results.cpp): a damaged line, a
# folder in the file's place, a line past kSweepRowBytes (sparse: no disk),
# a row made with other settings. Resume and --dry-run both refuse, naming the
# file and line, and change nothing (not even a torn tail is cut).
ROWS_SPEC="$TMP/rows_spec.yaml"
printf 'seeds: [0, 1]\nplanners: [stop]\nscenarios: [%s]\n' "$(realpath "$HERE/../../scenarios/static.yaml")" >"$ROWS_SPEC"
mkdir -p "$W/rows_damaged" "$W/rows_folder/episodes.jsonl" "$W/rows_long" "$W/rows_other"
printf '{"key":"a"}\nnot json\n{"key":"b"}\n' >"$W/rows_damaged/episodes.jsonl"
truncate -s 300M "$W/rows_long/episodes.jsonl"
printf '{"key":"static/stop/-/0","config":"0000000000000000"}\n' >"$W/rows_other/episodes.jsonl"
for dry in --dry-run --no-progress; do
  expect_error "rows: damaged line ($dry)" "rows_damaged/episodes.jsonl:2: not a sweep row" "" \
    sweep "$ROWS_SPEC" --out rows_damaged "$dry"
  expect_error "rows: line too long ($dry)" "rows_long/episodes.jsonl:1: a row longer than 268435456 bytes" "" \
    sweep "$ROWS_SPEC" --out rows_long "$dry"
done
expect_error "rows: a folder (--dry-run)" "rows_folder/episodes.jsonl: is a directory" "" \
  sweep "$ROWS_SPEC" --out rows_folder --dry-run
expect_error "rows: a folder" "rows_folder/episodes.jsonl: cannot open for appending" "" \
  sweep "$ROWS_SPEC" --out rows_folder --no-progress
expect_error "rows: other settings" "rows_other/episodes.jsonl:1: cell static/stop/-/0 was run with other settings" "" \
  sweep "$ROWS_SPEC" --out rows_other --no-progress
# export-obstacles: the one output guard (the record is an input; empty, hard-linked, folder, missing folder).
for out in r.json ./r.json; do
  expect_error "export-obstacles --csv input" "is the input" "--csv " export-obstacles r.json --csv "$out"
done
expect_error "export-obstacles empty --csv" "empty path" "" export-obstacles r.json --csv ""
expect_error "export-obstacles --csv hard link" "hard links" "" export-obstacles r.json --csv pair_a
expect_error "export-obstacles --csv folder" "is a directory" "" export-obstacles r.json --csv fr
expect_error "export-obstacles --csv missing folder" "no/such" "" export-obstacles r.json --csv no/such/o.csv

# expect_ok NAME CMD...: CMD (cwd $W) exits 0 within the limits; its stdout
# is left in $TMP/stdout for the caller.
expect_ok() {
  local name=$1
  shift
  runs=$((runs + 1))
  (cd "$W" && ulimit -v "$VLIMIT_KB" && exec timeout -s KILL 20 "$VOMCTS" "$@") >"$TMP/stdout" 2>"$TMP/stderr"
  local rc=$?
  [ $rc -eq 0 ] || fail "$name: $*: exit $rc (want 0): $(head -c 300 "$TMP/stderr")"
}

# ---- Crowd placement is near-linear: 100,000 generated pedestrians place in
# well under the time limit (an O(n^2) check of every pair took 36 s).
printf '%s\n' 'map: {width: 1000, height: 1000}' 'robot: {start: [1, 1], goal: [999, 999]}' \
  'episode: {dt: 0.4, substeps: 4, max_steps: 20}' 'obstacles:' \
  '  - {generator: square_crossing, count: 100000, radius: 0.3, side: 900, behaviour: orca}' >"$TMP/crowd_100k.yaml"
expect_ok "crowd: 100,000 pedestrians place" check "$TMP/crowd_100k.yaml"

# ---- Sweep rows as report, merge and compare read them (sweep/results.cpp):
# every field they use is type-checked, naming the file and line. The rows
# are a real sweep's, each with one field edited.
ROWS_BASE="$TMP/rows_base"
"$VOMCTS" sweep "$ROWS_SPEC" --out "$ROWS_BASE" --no-progress >/dev/null 2>&1 || fail "rows: base sweep failed"
row0=$(head -1 "$ROWS_BASE/episodes.jsonl")
edited_rows() {  # edited_rows DIR SED_EXPR: $W/DIR/episodes.jsonl = the base rows, the first one edited
  mkdir -p "$W/$1" && { printf '%s\n' "$row0" | sed "$2"; tail -n +2 "$ROWS_BASE/episodes.jsonl"; } >"$W/$1/episodes.jsonl"
}
edited_rows seed_negative 's/"seed":[0-9]*/"seed":-1/'
edited_rows seed_fraction 's/"seed":[0-9]*/"seed":1.5/'
edited_rows ns_string 's/"planning_ns":\[[0-9,]*\]/"planning_ns":["a"]/'
edited_rows config_number 's/"config":"[0-9a-f]*"/"config":12345/'
edited_rows record_number 's/^{/{"record":5,/'
edited_rows planner_number 's/"planner":"stop"/"planner":7/'
mkdir -p "$W/row_twice" && { cat "$ROWS_BASE/episodes.jsonl"; printf '%s\n' "$row0"; } >"$W/row_twice/episodes.jsonl"
for d in seed_negative seed_fraction; do
  expect_error "rows: report $d" "$d/episodes.jsonl:1: field 'seed' is not a whole number" "" report --no-figures "$d"
  expect_error "rows: merge $d" "$d/episodes.jsonl:1: field 'seed' is not a whole number" "" merge "$d" --out "merged_$d"
done
expect_error "rows: report planning_ns" "ns_string/episodes.jsonl:1: field 'planning_ns' holds \"a\"" "" report --no-figures ns_string
expect_error "rows: merge config" "config_number/episodes.jsonl:1: field 'config' has the wrong type" "" merge config_number --out merged
expect_error "rows: merge record" "record_number/episodes.jsonl:1: field 'record' has the wrong type" "" merge record_number --out merged
expect_error "rows: compare planner" "planner_number/episodes.jsonl:1: field 'planner' has the wrong type" "" \
  compare planner_number --baseline stop --against stop
key0=$(printf '%s\n' "$row0" | sed 's/.*"key":"\([^"]*\)".*/\1/')
expect_error "rows: report a row twice" "row_twice/episodes.jsonl:3: cell $key0 appears twice (also line 1)" "" \
  report --no-figures row_twice
expect_error "rows: merge a row twice" "row_twice/episodes.jsonl:3: cell $key0 appears twice" "" merge row_twice --out merged
# merge copies records only inside --out: a row's record "../escape.txt" must
# not write beside the output folder (nor read beside the input).
mkdir -p "$W/deep/src"
echo source >"$W/deep/escape.txt"
edited_rows deep/src 's/^{/{"record":"..\/escape.txt",/'
expect_error "merge: record outside --out" "record '../escape.txt' is not a path inside the sweep folder" "" \
  merge deep/src --out merged_deep
rm -rf "${W:?}/deep" "${W:?}"/seed_* "${W:?}/ns_string" "${W:?}/config_number" "${W:?}/record_number" \
  "${W:?}/planner_number" "${W:?}/row_twice"

if [ -n "$PLUGINS" ]; then
  # ---- Plugins: what a plugin's plan() throws, broken files, declarations --
  FLAKY="$PLUGINS/libbad_plugin_plan_throws.so"
  FLAKY_FILE=$(realpath "$FLAKY")
  expect_error "plugin: plan() throws 42" \
    "planner 'flaky' (plugin $FLAKY_FILE): plan() at step 0 of seed 1 threw something that is not a std::exception" "" \
    run s.yaml --plugin "$FLAKY" --planner flaky --set what=int --max-steps 3
  expect_error "plugin: plan() throws" "planner 'flaky' (plugin $FLAKY_FILE): plan() at step 0 of seed 1 threw: boom from plan" "" \
    run s.yaml --plugin "$FLAKY" --planner flaky --max-steps 3
  sed 's/planners: \[stop\]/planners: [{name: flaky, params: {what: int}}]/' "$ROWS_SPEC" >"$TMP/flaky_int.yaml"
  expect_error "plugin: sweep --fail-fast, plan() throws 42" \
    "(seed 0): planner 'flaky' (plugin $FLAKY_FILE): plan() at step 0 of seed 0 threw something that is not a std::exception; rerun it alone: vomcts run" "" \
    sweep "$TMP/flaky_int.yaml" --plugin "$FLAKY" --out "$TMP/ff" --no-progress --fail-fast --jobs 1
  # A truncated copy passes the ELF magic check; loading it must not SIGBUS.
  for pct in 30 45 60; do
    cp "$EXAMPLE_PLUGIN" "$TMP/cut_$pct.so"
    truncate -s $(($(stat -c %s "$EXAMPLE_PLUGIN") * pct / 100)) "$TMP/cut_$pct.so"
    expect_error "plugin: truncated to $pct%" "a truncated or damaged shared library" "" planners --plugin "$TMP/cut_$pct.so"
  done
  expect_error "plugin: parameter name" "parameter name 'a=b c' must be a letter" "" \
    planners --plugin "$PLUGINS/libbad_plugin_bad_param_name.so"
  expect_error "plugin: doc with ESC" "planner 'loud_doc': doc contains control character 0x1b" "" \
    planners --plugin "$PLUGINS/libbad_plugin_doc_control.so"
  # A hard link to a loaded plugin is the same plugin (docs/sdk.md).
  ln "$EXAMPLE_PLUGIN" "$TMP/linked.so" 2>/dev/null || cp "$EXAMPLE_PLUGIN" "$TMP/linked.so"
  if [ "$(stat -c %i "$EXAMPLE_PLUGIN")" = "$(stat -c %i "$TMP/linked.so")" ]; then
    expect_ok "plugin: a hard link is the same plugin" planners --plugin "$EXAMPLE_PLUGIN" --plugin "$TMP/linked.so"
  fi
  # check and render take --plugin: a scenario whose planner: is a plugin's.
  sed 's/planner: straight/planner: potential_field/' "$S" >"$TMP/pf.yaml"
  expect_ok "plugin: check --plugin" check "$TMP/pf.yaml" --plugin "$EXAMPLE_PLUGIN"
  expect_ok "plugin: render --plugin" render "$TMP/pf.yaml" --plugin "$EXAMPLE_PLUGIN" --png "$TMP/pf.png"

  # ---- A sweep survives a failing cell: 20 cells, one of which (seed 9: its
  # step-0 draw is the only one below 0.06) throws. 19 rows and one error row;
  # the sweep exits 1 saying so, report counts it, resume keeps it,
  # --retry-failed reruns only it, and its rerun command reproduces it.
  printf 'seeds: {from: 0, count: 20}\nplanners: [{name: flaky, params: {fail_below: 0.06}}]\nscenarios: [%s]\n' \
    "$(realpath "$HERE/../../scenarios/static.yaml")" >"$TMP/flaky20.yaml"
  F20="$TMP/f20"
  runs=$((runs + 1))
  "$VOMCTS" sweep "$TMP/flaky20.yaml" --plugin "$FLAKY" --out "$F20" --no-progress --jobs 2 >"$TMP/stdout" 2>"$TMP/stderr"
  rc=$?
  errors=$(grep -c '"outcome":"error"' "$F20/episodes.jsonl")
  total=$(wc -l <"$F20/episodes.jsonl")
  [ $rc -eq 1 ] || fail "sweep survives: exit $rc (want 1): $(head -c 300 "$TMP/stderr")"
  { [ "$total" -eq 20 ] && [ "$errors" -eq 1 ]; } || fail "sweep survives: $total rows, $errors error rows (want 20, 1)"
  grep -q '"error":"planner '"'"'flaky'"'"' (plugin [^"]*): plan() at step 0 of seed [0-9]* threw: boom from plan"' "$F20/episodes.jsonl" ||
    fail "sweep survives: the error row lacks the plugin's message"
  grep -q "1 of 20 cells failed" "$TMP/stderr" || fail "sweep survives: stderr does not say 1 of 20 failed: $(cat "$TMP/stderr")"
  rerun=$(grep '"outcome":"error"' "$F20/episodes.jsonl" | sed 's/.*"rerun":"\([^"]*\)".*/\1/')
  case "$rerun" in
    "vomcts run "*"--plugin "*"--seed 9"*) ;;
    *) fail "sweep survives: the rerun command lacks --plugin or --seed 9: $rerun" ;;
  esac
  runs=$((runs + 1))
  # shellcheck disable=SC2086 # the command's words, as a user pastes them
  (cd "$TMP" && exec "$VOMCTS" ${rerun#vomcts }) >/dev/null 2>"$TMP/stderr"
  rc=$?
  { [ $rc -eq 1 ] && grep -q "boom from plan" "$TMP/stderr"; } ||
    fail "sweep survives: the rerun command does not reproduce the failure (exit $rc): $(cat "$TMP/stderr")"
  expect_ok "sweep survives: report" report --no-figures "$F20"
  grep -q "incomplete: static/flaky/-: 0 of 20 cells missing, 1 failed" "$TMP/stdout" ||
    fail "sweep survives: report does not count the failed cell: $(tail -c 300 "$TMP/stdout")"
  expect_ok "sweep survives: resume keeps the error row" sweep "$TMP/flaky20.yaml" --plugin "$FLAKY" --out "$F20" --no-progress
  grep -q "20 already done, 0 run" "$TMP/stdout" || fail "sweep survives: resume reran cells: $(cat "$TMP/stdout")"
  runs=$((runs + 1))
  "$VOMCTS" sweep "$TMP/flaky20.yaml" --plugin "$FLAKY" --out "$F20" --no-progress --retry-failed >"$TMP/stdout" 2>/dev/null
  { grep -q "19 already done, 1 run" "$TMP/stdout" && [ "$(wc -l <"$F20/episodes.jsonl")" -eq 20 ]; } ||
    fail "sweep survives: --retry-failed did not rerun just the failed cell: $(cat "$TMP/stdout")"
  # Half a sweep (shard 1 of 2): report names the cells still missing.
  "$VOMCTS" sweep "$TMP/flaky20.yaml" --plugin "$FLAKY" --out "$TMP/half" --no-progress --shard 1/2 >/dev/null 2>&1
  expect_ok "sweep: report of half a sweep" report --no-figures "$TMP/half"
  grep -q "incomplete: static/flaky/-: 10 of 20 cells missing" "$TMP/stdout" ||
    fail "sweep: report does not count missing cells: $(tail -c 300 "$TMP/stdout")"
fi

# export-obstacles of a recorded scene: a person who enters after step 0 cannot
# be replayed by a playback file, so the export refuses instead of dropping them.
printf '%s\n' 'map: {width: 10, height: 10}' 'robot: {start: [1, 1], goal: [9, 9]}' \
  'episode: {dt: 0.4, substeps: 4, max_steps: 12}' 'obstacles:' \
  "  - {recorded: $(realpath "$HERE/recorded/late_entry.txt"), format: obsmat, fps: 15}" >"$TMP/late.yaml"
"$VOMCTS" run "$TMP/late.yaml" --planner stop --out "$TMP/late.json" >/dev/null 2>&1 || fail "late entry: run failed"
expect_error "export-obstacles: a person enters later" "record: obstacle 1 enters at step 5 (after the start)" "" \
  export-obstacles "$TMP/late.json" --csv late.csv

# ---- Budgets: the largest specs the limits allow must plan, within 500 MiB --
# (docs/hardening.md, kSweepCells): 10^6 cells as 1000 seeds x a 10x10x10 grid,
# and as 10^6 seeds. Address space, not RSS: a stricter measure. Meaningless
# under a sanitizer's shadow memory, so the sanitized build skips it.
BUDGET_KB=512000
expect_plan() {
  local name=$1 cells=$2
  shift 2
  runs=$((runs + 1))
  (cd "$W" && ulimit -v "$BUDGET_KB" && exec timeout -s KILL 20 "$VOMCTS" "$@") >"$TMP/stdout" 2>"$TMP/stderr"
  local rc=$?
  if [ $rc -ne 0 ]; then
    fail "$name: exit $rc within $BUDGET_KB KB: $(head -c 300 "$TMP/stderr")"
  elif ! grep -q ": $cells cells in this shard" "$TMP/stdout"; then
    fail "$name: no '$cells cells' in: $(tail -c 300 "$TMP/stdout")"
  fi
}
if [ "${VOMCTS_HOSTILE_NO_VLIMIT:-0}" != 1 ]; then
  before=$(snapshot)
  expect_plan "10^6 cells (grid)" 1000000 sweep "$HERE/budget/cells_at_cap_grid.yaml" --out out --dry-run
  expect_plan "10^6 cells (seeds)" 1000000 sweep "$HERE/budget/cells_at_cap_seeds.yaml" --out out --dry-run
  [ "$before" = "$(snapshot)" ] || fail "budget: --dry-run changed the working folder"
fi

echo "hostile: $runs runs, $failures failures"
[ "$failures" -eq 0 ]
