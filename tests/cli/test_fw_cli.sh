#!/usr/bin/env bash
# auv-fw from the outside: help, bad arguments (exit 2), the bus key's file refused (exit 1,
# named), a missing CAN interface (exit 1, named), and the loopback stand-in vehicle in both
# tick modes with the exit report.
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

echo 000102030405060708090a0b0c0d0e0f > "$dir/key"
chmod 600 "$dir/key"
"$fw" --bus nocan9 >"$dir/out" 2>&1
check "a CAN interface without --key: exit 2, named" "[ $? -eq 2 ] && grep -q -- 'needs --key FILE and --freshness FILE' '$dir/out'"
"$fw" --bus nocan9 --key "$dir/nokey" --freshness "$dir/fresh" >"$dir/out" 2>&1
check "a missing key file: exit 1, named" "[ $? -eq 1 ] && grep -q -- \"--key $dir/nokey\" '$dir/out'"
cp "$dir/key" "$dir/open.key" && chmod 644 "$dir/open.key"
"$fw" --bus nocan9 --key "$dir/open.key" --freshness "$dir/fresh" >"$dir/out" 2>&1
check "a key file others may read: exit 1, with the remedy" "[ $? -eq 1 ] && grep -q 'chmod 600' '$dir/out'"
printf 'garbage that is not a freshness table' > "$dir/bad.fresh"
"$fw" --bus nocan9 --key "$dir/key" --freshness "$dir/bad.fresh" >"$dir/out" 2>&1
check "a freshness file that fails its checks: exit 1, named" "[ $? -eq 1 ] && grep -q 'fails its checks' '$dir/out'"
"$fw" --bus nocan9 --key "$dir/key" --freshness "$dir/fresh" >"$dir/out" 2>&1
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
