#!/usr/bin/env bash
# auv-sim campaign from the outside: seeded reproducibility, --jobs 1 equal to --jobs N,
# shards merged equal to the unsharded campaign, Ctrl-C then --resume equal to one run, a
# written draw that replays its row exactly, and bad specs refused with file, key and
# problem (exit 2, nothing written).
set -u
sim=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; else echo "ok: $1"; fi; }
same() { cmp -s "$1/runs.csv" "$2/runs.csv" && cmp -s "$1/summary.json" "$2/summary.json"; }

cat >"$dir/spec.toml" <<'TOML'
[campaign]
name = "cli-test"
seed = 11
draws = 6
scenarios = ["paper-spiral"]
baseline = "pid"
[[autopilot]]
name = "ann"
controller = "ann"
[[autopilot]]
name = "pid"
controller = "pid"
[model_error]
level = "pm30"
[navigation]
profile = "nav-grade"
latency_ticks = [0, 2]
[current]
speed_mps = [0.0, 0.3]
direction_deg = [0, 360]
[initial]
heading_deg = [-10, 10]
TOML
sed 's/seed = 11/seed = 12/' "$dir/spec.toml" >"$dir/other-seed.toml"
run() { "$sim" campaign --no-plots --quiet "$@"; }

"$sim" campaign --quiet --spec "$dir/spec.toml" --out "$dir/a" --jobs 2
check "a campaign runs (exit 0)" "[ $? -eq 0 ]"
check "report plots: a CDF per metric and the sensitivity plots" \
  "[ -s '$dir/a/plots/paper-spiral_cdf_cross_track_rms_m.png' ] && [ \$(ls '$dir/a/plots/' | grep -c '_vs_.*png\$') -ge 2 ]"
check "report.md links its plots" "grep -q '](plots/paper-spiral_cdf_depth_rms_m.png)' '$dir/a/report.md'"
for f in runs.csv summary.json report.md manifest.json spec.toml; do
  check "writes $f" "[ -s '$dir/a/$f' ]"
done
check "runs.csv: 12 rows (6 draws x 2 autopilots) + header" "[ \$(wc -l < '$dir/a/runs.csv') -eq 13 ]"
check "no partial file left" "[ ! -e '$dir/a/runs.partial.csv' ]"
check "summary.json holds no times or paths" "! grep -Eq '$dir|[0-9]{4}-[0-9]{2}-[0-9]{2}T' '$dir/a/summary.json'"
check "manifest has the git revision" "grep -q '\"git_revision\"' '$dir/a/manifest.json'"
check "report shows the paired table" "grep -q 'median ratio' '$dir/a/report.md'"

run --spec "$dir/spec.toml" --out "$dir/b" --jobs 1
check "seeded: the same spec again gives the same bytes; --jobs 1 equals --jobs 2" "same '$dir/a' '$dir/b'"
run --spec "$dir/other-seed.toml" --out "$dir/c"
check "another seed draws another world" "! cmp -s '$dir/a/runs.csv' '$dir/c/runs.csv'"

for k in 0 1 2; do run --spec "$dir/spec.toml" --out "$dir/s$k" --shard $k/3; done
"$sim" campaign merge --no-plots --quiet --out "$dir/m" "$dir/s2" "$dir/s0" "$dir/s1"
check "merge of 3 shards: exit 0" "[ $? -eq 0 ]"
check "merged runs.csv and summary.json equal the unsharded campaign byte for byte" "same '$dir/a' '$dir/m'"
"$sim" campaign merge --no-plots --quiet --out "$dir/m2" "$dir/s0" "$dir/s1" >"$dir/out" 2>&1
check "merge with a shard missing: exit 2, says which" "[ $? -eq 2 ] && grep -q 'shard 2/3 is missing' '$dir/out'"

# Ctrl-C in the middle, then --resume: the same bytes as one uninterrupted run.
sed 's/draws = 6/draws = 40/' "$dir/spec.toml" >"$dir/long.toml"
run --spec "$dir/long.toml" --out "$dir/full"
"$sim" campaign --no-plots --quiet --spec "$dir/long.toml" --out "$dir/r" &
pid=$!
for _ in $(seq 1 100); do
  [ -s "$dir/r/runs.partial.csv" ] && [ "$(wc -l <"$dir/r/runs.partial.csv")" -ge 10 ] && break
  sleep 0.1
done
kill -INT $pid
wait $pid
rc=$?
check "Ctrl-C: exit 130" "[ $rc -eq 130 ]"
check "Ctrl-C: only whole rows (every line has the header's field count)" \
  "awk -F, 'NR==1{n=NF} NF!=n{bad=1} END{exit bad}' '$dir/r/runs.partial.csv' && [ \"\$(tail -c1 '$dir/r/runs.partial.csv' | od -An -c | tr -d ' ')\" = '\\n' ]"
check "Ctrl-C: no runs.csv yet" "[ ! -e '$dir/r/runs.csv' ]"
run --spec "$dir/long.toml" --out "$dir/r"
check "without --resume a started campaign is refused (exit 2)" "[ $? -eq 2 ]"
run --spec "$dir/long.toml" --out "$dir/r" --resume
check "--resume: exit 0" "[ $? -eq 0 ]"
check "--resume gives the same bytes as one run" "same '$dir/r' '$dir/full'"
run --spec "$dir/spec.toml" --out "$dir/r" --resume >"$dir/out" 2>&1
check "--resume with another spec: exit 2" "[ $? -eq 2 ]"

# A written draw replays its row: the mission's truth metrics equal the campaign's.
"$sim" campaign draw --quiet --spec "$dir/spec.toml" --draw 4 --autopilot ann --out "$dir/d4.toml"
check "draw: writes a scenario file" "[ -s '$dir/d4.toml' ]"
"$sim" mission --scenario "$dir/d4.toml" --controller ann --gains tuned --out "$dir/replay" --quiet --no-plots
row=$(awk -F, 'NR==1{for(i=1;i<=NF;i++)c[$i]=i} $1==4 && $3=="ann"{print $(c["cross_track_rms_m"])}' "$dir/a/runs.csv")
replayed=$(python3 -c "import json;print('%.9g' % json.load(open('$dir/replay/summary.json'))['steady']['cross_track_rms_m'])")
check "the replayed draw has the row's steady cross-track RMS ($row = $replayed)" "[ '$row' = '$replayed' ]"
check "the replay's summary carries the drawn world" "grep -q '\"model_error\"' '$dir/replay/summary.json'"

# Bad specs: exit 2, a message naming the file, the key and the problem, nothing written.
bad() {  # bad NAME 'sed expression' 'expected text'
  sed "$2" "$dir/spec.toml" >"$dir/$1.toml"
  run --spec "$dir/$1.toml" --out "$dir/out-$1" >"$dir/$1.err" 2>&1
  local rc=$?
  check "bad spec ($1): exit 2" "[ $rc -eq 2 ]"
  check "bad spec ($1): says '$3'" "grep -q -- \"$3\" '$dir/$1.err' && grep -q '$1.toml' '$dir/$1.err'"
  check "bad spec ($1): nothing written" "[ ! -e '$dir/out-$1' ]"
}
bad draws0 's/draws = 6/draws = 0/' 'campaign.draws: must be an integer in \[1'
bad level 's/level = "pm30"/level = "pm50"/' 'model_error.level: must be'
bad profile 's/nav-grade/gps-grade/' 'navigation.profile: must be one of'
bad range 's/speed_mps = \[0.0, 0.3\]/speed_mps = [0.3, 0.0]/' 'current.speed_mps: \[low, high\] must have low <= high'
bad key 's/^seed = 11/sead = 11/' 'campaign.sead: unknown key'
bad scenario 's/paper-spiral/no-such-path/' "unknown scenario 'no-such-path'"
bad controller 's/controller = "pid"/controller = "lqr"/' 'autopilot\[1\].controller'
bad baseline 's/baseline = "pid"/baseline = "mpc"/' 'campaign.baseline'
bad latency 's/latency_ticks = \[0, 2\]/latency_ticks = [0, 2.5]/' 'navigation.latency_ticks'
"$sim" campaign --spec "$dir/nope.toml" --out "$dir/out-nope" >"$dir/nope.err" 2>&1
check "missing spec file: exit 2 and says so" "[ $? -eq 2 ] && grep -q 'nope.toml' '$dir/nope.err'"
"$sim" campaign --spec "$dir/spec.toml" --out "$dir/out-shard" --shard 3/3 >"$dir/sh.err" 2>&1
check "bad --shard: exit 2" "[ $? -eq 2 ] && grep -q 'shard must be K/N' '$dir/sh.err'"
"$sim" campaign --check --spec "$dir/spec.toml" >"$dir/check" 2>&1
check "--check: a good spec, exit 0, says what it would fly" "[ $? -eq 0 ] && grep -q '12 runs' '$dir/check'"
"$sim" campaign --check --spec "$dir/level.toml" >"$dir/check" 2>&1
check "--check: a bad spec, exit 2" "[ $? -eq 2 ] && grep -q 'model_error.level' '$dir/check'"
"$sim" campaign --help >"$dir/help" 2>&1
check "--help shows the spec schema" "grep -q 'model_error' '$dir/help' && grep -q -- '--shard' '$dir/help'"
exit $fail
