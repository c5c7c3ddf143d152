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
#   tests/hostile/run.sh build/tools/vomcts
#
# Kinds (folder): scenario/ and expect/ (check, run, render, test),
# spec/ (sweep --dry-run), record/ (replay, export-obstacles: each NAME.json
# has NAME.expect, one "COMMAND: TEXT" line per command that must refuse it).
# Output-safety cases follow, then budget/ (specs at the limits that must plan
# within the memory budget).
set -u
VOMCTS=$(realpath "$1")
SRC=$(cd "$(dirname "$0")" && pwd)
TMP=$(mktemp -d)
trap 'chmod -R u+w "$TMP" 2>/dev/null; rm -rf "$TMP"' EXIT
# The cases run from a copy, beside which the one generated input lives: a
# playback CSV above the size limit, sparse (no disk, no time).
HERE="$TMP/cases/tests/hostile"
mkdir -p "$HERE" && cp -r "$SRC"/. "$HERE"/ && ln -s "$SRC/../../scenarios" "$TMP/cases/scenarios"
ln -s "$SRC/../../experiments" "$TMP/cases/experiments"
truncate -s 600M "$HERE/playback/huge_sparse.csv"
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
