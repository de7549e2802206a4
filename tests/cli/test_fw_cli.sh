#!/usr/bin/env bash
# auv-fw from the outside: help, bad arguments (exit 2), a missing CAN interface (exit 1,
# named), and the loopback stand-in vehicle in both tick modes with the exit report.
set -u
fw=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; else echo "ok: $1"; fi; }

"$fw" --help >"$dir/out" 2>&1
check "--help: exit 0" "[ $? -eq 0 ]"
check "--help: names the bus and tick options" "grep -q -- '--bus' '$dir/out' && grep -q -- '--tick' '$dir/out'"

"$fw" --tick fast >"$dir/out" 2>&1
check "bad --tick: exit 2" "[ $? -eq 2 ]"
check "bad --tick: message" "grep -q -- '--tick must be sync or realtime' '$dir/out'"
"$fw" --controller fuzzy >"$dir/out" 2>&1
check "bad --controller: exit 2" "[ $? -eq 2 ]"
"$fw" --bogus >"$dir/out" 2>&1
check "unknown argument: exit 2" "[ $? -eq 2 ]"
"$fw" --bus >"$dir/out" 2>&1
check "missing value: exit 2" "[ $? -eq 2 ] && grep -q 'needs a value' '$dir/out'"

"$fw" --bus nocan9 >"$dir/out" 2>&1
check "missing CAN interface: exit 1" "[ $? -eq 1 ]"
check "missing CAN interface: named, with the remedy" "grep -q \"cannot open CAN interface 'nocan9'\" '$dir/out' && grep -q 'ip link add dev vcan0 type vcan' '$dir/out'"

"$fw" --bus loopback --tick sync --ticks 40 >"$dir/out" 2>&1
check "loopback, sync: exit 0" "[ $? -eq 0 ]"
check "loopback, sync: stops after 40 ticks in RUN" "grep -q 'stopped after 40 ticks (bus loopback, tick sync); mode RUN' '$dir/out'"
check "loopback, sync: cycle-time statistics" "grep -q 'cycle time \[us\]: p50 ' '$dir/out'"
check "loopback, sync: no receive errors" "grep -q 'rejected 0 ' '$dir/out'"

"$fw" --bus loopback --tick realtime --ticks 5 --quiet >"$dir/out" 2>&1
check "loopback, realtime: exit 0" "[ $? -eq 0 ]"
check "loopback, realtime: jitter statistics" "grep -q 'wake-up lateness \[us\]: p50 ' '$dir/out'"
check "loopback, realtime: says what scheduling it got" "grep -q 'scheduling: SCHED_' '$dir/out'"
check "loopback, realtime: no overruns" "grep -q 'overruns 0' '$dir/out'"
exit $fail
