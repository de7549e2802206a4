#!/usr/bin/env bash
# auv-sim mission / compare-tracks / report from the outside: a good run writes its
# files; bad input exits 2 with a message naming the problem and leaves no log behind.
set -u
sim=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; else echo "ok: $1"; fi; }

"$sim" mission --scenario paper-spiral --current-mps 0.25 --out "$dir/run" --quiet --no-plots
check "paper mission completes (exit 0)" "[ $? -eq 0 ]"
for f in log.csv summary.json path.csv; do check "writes $f" "[ -s '$dir/run/$f' ]"; done
check "summary names the scenario" "grep -q '\"scenario\": \"paper-spiral\"' '$dir/run/summary.json'"
check "summary has steady and full" "grep -q '\"steady\"' '$dir/run/summary.json' && grep -q '\"full\"' '$dir/run/summary.json'"
check "summary says completed" "grep -q '\"completed\": true' '$dir/run/summary.json'"

"$sim" mission --scenario paper-spiral --duration-s 30 --out "$dir/short" --quiet --no-plots
check "time running out first: exit 3" "[ $? -eq 3 ]"
check "short run: completed false" "grep -q '\"completed\": false' '$dir/short/summary.json'"

"$sim" report "$dir/run" >"$dir/table" 2>&1
check "report prints a row" "grep -q '| ann | tuned | 0.25 | yes |' '$dir/table'"
"$sim" compare-tracks --a "$dir/run" --b "$dir/run" >"$dir/cmp" 2>&1
check "a run compared with itself: zero distance" "grep -q '\"horizontal_rms_m\": 0.0' '$dir/cmp'"

"$sim" mission --scenario nowhere --out "$dir/bad1" >"$dir/out" 2>&1
check "unknown scenario: exit 2" "[ $? -eq 2 ]"
check "unknown scenario: named with the known ones" "grep -q \"unknown scenario 'nowhere'\" '$dir/out' && grep -q paper-spiral '$dir/out'"
check "unknown scenario: no log" "[ ! -e '$dir/bad1/log.csv' ]"

printf 'name = "x"\n[start]\nnorth_m = 0\neast_m = 0\ndepth_m = 5\nheading_deg = "north"\n[[path]]\ntype = "line"\nfrom = [0,0,5]\nto = [50,0,5]\n' >"$dir/mine.toml"
"$sim" mission --scenario "$dir/mine.toml" --out "$dir/bad2" >"$dir/out" 2>&1
check "bad user scenario: exit 2" "[ $? -eq 2 ]"
check "bad user scenario: names file and key" "grep -q 'mine.toml: start.heading_deg: must be a number' '$dir/out'"

"$sim" mission --scenario paper-spiral --controller fuzzy --out "$dir/bad3" >"$dir/out" 2>&1
check "bad controller: exit 2" "[ $? -eq 2 ]"
check "bad controller: message" "grep -q -- '--controller' '$dir/out'"
exit $fail
