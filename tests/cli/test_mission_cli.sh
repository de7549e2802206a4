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
for f in log.csv node.csv summary.json path.csv; do check "writes $f" "[ -s '$dir/run/$f' ]"; done
check "node.csv: one row per log row" "[ \$(wc -l < '$dir/run/node.csv') -eq \$(wc -l < '$dir/run/log.csv') ]"
check "node.csv: the node ran (mode 2) every tick" "awk -F, 'NR>1 && \$3!=2{bad=1} END{exit bad}' '$dir/run/node.csv'"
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
"$sim" mission --scenario paper-spiral --current-mps 0.25 --out "$dir/again" --quiet --no-plots
check "the in-process run is reproducible byte for byte" "cmp -s '$dir/run/log.csv' '$dir/again/log.csv'"

"$sim" mission --scenario paper-spiral --duration-s 210 --nav-cut-at-s 200 --out "$dir/cut" --quiet --no-plots 2>"$dir/out"
check "navigation cut: reports the failsafe 0.3 s after the last navigation" "grep -q 'failsafe at 200.2 s (0.3 s after the last navigation at 199.9 s), RUN command at 202.0 s, RUN again at 202.0 s' '$dir/out'"
check "navigation cut: node.csv shows FAILSAFE (mode 4)" "grep -q '^200.2,0,4,' '$dir/cut/node.csv'"

"$sim" mission --scenario paper-spiral --bus nocan5 --out "$dir/bad4" >"$dir/out" 2>&1
check "a CAN interface without --key: exit 2, named" "[ $? -eq 2 ] && grep -q -- 'needs --key FILE and --freshness FILE' '$dir/out'"
"$sim" mission --scenario paper-spiral --key "$dir/k" --out "$dir/bad4" >"$dir/out" 2>&1
check "--key in this process: exit 2, named" "[ $? -eq 2 ] && grep -q -- '--key and --freshness go with --bus IFACE' '$dir/out'"
echo 000102030405060708090a0b0c0d0e0f > "$dir/key"
chmod 644 "$dir/key"
"$sim" mission --scenario paper-spiral --bus nocan5 --key "$dir/key" --freshness "$dir/fresh" --out "$dir/bad4" >"$dir/out" 2>&1
check "a key file others may read: exit 1, with the remedy" "[ $? -eq 1 ] && grep -q 'chmod 600' '$dir/out' && [ ! -e '$dir/bad4/log.csv' ]"
chmod 600 "$dir/key"
"$sim" mission --scenario paper-spiral --bus nocan5 --key "$dir/key" --freshness "$dir/fresh" --out "$dir/bad4" >"$dir/out" 2>&1
check "missing CAN interface: exit 1" "[ $? -eq 1 ]"
check "missing CAN interface: named, with the remedy" "grep -q \"cannot open CAN interface 'nocan5'\" '$dir/out' && grep -q 'ip link add dev vcan0 type vcan' '$dir/out'"

"$sim" mission --scenario paper-spiral --tick realtime --out "$dir/bad5" >"$dir/out" 2>&1
check "realtime without a CAN interface: exit 2" "[ $? -eq 2 ]"
check "realtime without a CAN interface: message" "grep -q -- '--tick realtime needs --bus' '$dir/out'"

"$sim" mission --scenario paper-spiral --paper-conditions --fin-limit-deg 20 --current-mps 0.25 --out "$dir/paper" --quiet --no-plots
check "paper conditions: completes (exit 0)" "[ $? -eq 0 ]"
check "paper conditions: 0.01 s ticks in log.csv" "sed -n '2,3p' '$dir/paper/log.csv' | cut -d, -f1 | tr '\\n' ' ' | grep -q '^0.00 0.01 '"
check "paper conditions: summary says so" "grep -q '\"control_period_s\": 0.01' '$dir/paper/summary.json' && grep -q '\"fin_limit_deg\": 20' '$dir/paper/summary.json'"
check "paper conditions: convergence times" "grep -q '\"cross_track_s\": [0-9]' '$dir/paper/summary.json'"
"$sim" mission --scenario paper-spiral --paper-conditions --core fixed --out "$dir/bad6" >"$dir/out" 2>&1
check "paper conditions with the fixed core: exit 2" "[ $? -eq 2 ] && grep -q -- '--paper-conditions flies the float core alone' '$dir/out'"
"$sim" mission --scenario paper-spiral --control-period-s 0.01 --out "$dir/bad7" >"$dir/out" 2>&1
check "a control period without paper conditions: exit 2" "[ $? -eq 2 ] && [ ! -e '$dir/bad7/log.csv' ]"
"$sim" mission --scenario paper-spiral --paper-conditions --control-period-s 0.015 --out "$dir/bad8" >"$dir/out" 2>&1
check "a control period that is not whole plant steps: exit 2" "[ $? -eq 2 ] && grep -q 'whole number' '$dir/out'"
exit $fail
