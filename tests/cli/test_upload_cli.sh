#!/usr/bin/env bash
# auv-sim upload from the outside: a scenario's path to a node in this process (loopback)
# is stored and read back equal; its bytes are the documented layout with zlib's CRC-32; a
# path the node cannot fly is refused with the reason (exit 3); bad input exits 2.
set -u
sim=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; else echo "ok: $1"; fi; }

"$sim" upload lawnmower --bus loopback >"$dir/out" 2>"$dir/err"
check "lawnmower to a node in this process: exit 0" "[ $? -eq 0 ]"
check "the node stored it: result ok" "grep -q '\"result\": \"ok\"' '$dir/out'"
check "five segments, 159 bytes" "grep -q '\"segments\": 5' '$dir/out' && grep -q '\"bytes\": 159' '$dir/out'"
check "read back equal" "grep -q '\"read_back_equal\": true' '$dir/out'"
crc=$(sed -n 's/.*"crc32": \([0-9]*\).*/\1/p' "$dir/out")
node_crc=$(sed -n 's/.*"node_crc32": \([0-9]*\).*/\1/p' "$dir/out")
check "the node's CRC is the upload's" "[ -n '$crc' ] && [ '$crc' = '$node_crc' ]"

"$sim" upload lawnmower --print-hex >"$dir/hex"
check "--print-hex: exit 0" "[ $? -eq 0 ]"
if command -v python3 >/dev/null; then
  check "--print-hex: zlib's crc32 of the bytes before the CRC field is the field" \
    "python3 -c \"import sys,zlib; b=bytes.fromhex(open('$dir/hex').read().strip()); sys.exit(0 if len(b)==159 and zlib.crc32(b[:-4])==int.from_bytes(b[-4:],'little')==$crc else 1)\""
fi
check "--print-hex: service 01, version 01, five segments" "grep -q '^0101010005' '$dir/hex'"

cat >"$dir/tight.toml" <<'TOML'
name = "tight"
[start]
north_m = 0
east_m = 0
depth_m = 5
heading_deg = 0
[[path]]
type = "line"
from = [0.0, 0.0, 5.0]
to = [100.0, 0.0, 5.0]
[[path]]
type = "arc"
centre_north_m = 100.0
centre_east_m = 10.0
radius_m = 10.0
start_bearing_deg = 270.0
sweep_deg = 90.0
direction = "clockwise"
depth_m = 5.0
TOML
"$sim" upload "$dir/tight.toml" --bus loopback >"$dir/out" 2>"$dir/err"
check "a 10 m turn: refused by the node, exit 3" "[ $? -eq 3 ]"
check "the reason and the segment are named" "grep -q 'turn tighter than the vehicle can fly (segment 1)' '$dir/err'"

"$sim" upload nowhere --bus loopback >"$dir/out" 2>&1
check "unknown scenario: exit 2" "[ $? -eq 2 ]"
check "unknown scenario: named" "grep -q \"unknown scenario 'nowhere'\" '$dir/out'"
"$sim" upload lawnmower >"$dir/out" 2>&1
check "no --bus: exit 2 with a message" "[ $? -eq 2 ] && grep -q -- '--bus' '$dir/out'"
"$sim" upload lawnmower --bus nocan7 >"$dir/out" 2>&1
check "missing CAN interface: exit 1, named" "[ $? -eq 1 ] && grep -q \"cannot open CAN interface 'nocan7'\" '$dir/out'"
"$sim" upload lawnmower --bus loopback --mission-id 70000 >"$dir/out" 2>&1
check "mission id beyond 16 bits: exit 2" "[ $? -eq 2 ]"
"$sim" upload --help >"$dir/out" 2>&1
check "--help explains the exit codes" "grep -q 'Exit 0 stored and read back equal' '$dir/out'"

exit $fail
