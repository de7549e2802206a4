#!/usr/bin/env bash
# auv-sim maneuver from the outside: help, a good run, and bad input (exit 2, a message
# naming the problem, no output file).
set -u
sim=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; else echo "ok: $1"; fi; }

"$sim" maneuver --help >"$dir/help" 2>&1
check "help exits 0" "[ $? -eq 0 ]"
check "help explains the rudder sign" "grep -q 'port' '$dir/help'"

"$sim" maneuver --rpm 1200 --rudder-deg 10 --duration-s 5 --out "$dir/ok.csv" >/dev/null 2>&1
check "good run exits 0" "[ $? -eq 0 ]"
check "header line" "[ \"\$(head -1 '$dir/ok.csv')\" = 't,u,v,w,p,q,r,x,y,z,phi,theta,psi,delta_r,delta_s,n_port,n_stbd,surfaced' ]"
check "51 data rows" "[ \$(wc -l < '$dir/ok.csv') -eq 52 ]"

bad() {  # bad <name> <expected word in the message> <args...>
  local name=$1 word=$2; shift 2
  "$sim" maneuver "$@" --out "$dir/bad.csv" >"$dir/out" 2>&1
  local rc=$?
  check "$name: exit 2" "[ $rc -eq 2 ]"
  check "$name: message names '$word'" "grep -q -- '$word' '$dir/out'"
  check "$name: no output file" "[ ! -e '$dir/bad.csv' ] && [ -z \"\$(ls -A '$dir' | grep partial)\" ]"
}
bad "rpm over the limit" "--rpm" --rpm 5000 --duration-s 5
bad "stock limit" "1500" --rpm 1600 --propeller stock --duration-s 5
bad "missing duration" "duration-s" --rpm 1000
bad "not a number" "rpm" --rpm fast --duration-s 5
bad "negative duration" "--duration-s" --rpm 1000 --duration-s -3
bad "window reversed" "--until-s" --rpm 1000 --from-s 5 --until-s 2 --duration-s 10
bad "unknown option" "--bogus" --rpm 1000 --duration-s 5 --bogus 1

"$sim" maneuver --rpm 1000 --duration-s 5 --out "$dir/no/such/dir/x.csv" >"$dir/out" 2>&1
check "unwritable path: exit 2" "[ $? -eq 2 ]"
check "unwritable path: message" "grep -q 'cannot write' '$dir/out'"

"$sim" >/dev/null 2>&1
check "no subcommand: exit 2" "[ $? -eq 2 ]"
exit $fail
