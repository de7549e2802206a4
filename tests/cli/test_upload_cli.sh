#!/usr/bin/env bash
# auv-sim upload from the outside: a scenario's path to a node in this process (loopback)
# is stored and read back equal; its bytes are the documented layout with zlib's CRC-32,
# sealed for the transfer (OpenSSL's CMAC agrees); a path the node cannot fly is refused
# with the reason (exit 3); bad input exits 2.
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

# --print-hex seals the request (docs/security.md, "Missions"): it needs the bus key and a
# freshness file, and each request takes the next value of the transfer stream.
"$sim" upload lawnmower --print-hex >"$dir/out" 2>&1
check "--print-hex without --key: exit 2, named" "[ $? -eq 2 ] && grep -q -- '--key FILE' '$dir/out'"
key="$dir/bus.key"
(umask 077 && echo 000102030405060708090a0b0c0d0e0f >"$key")
"$sim" upload lawnmower --print-hex --print-read-back-hex --key "$key" --freshness "$dir/op.fresh" >"$dir/hex"
check "--print-hex --print-read-back-hex: exit 0, two lines" "[ $? -eq 0 ] && [ \$(wc -l <'$dir/hex') -eq 2 ]"
if command -v python3 >/dev/null; then
  check "--print-hex: zlib's crc32 of the bytes before the CRC field is the field" \
    "python3 -c \"import sys,zlib; b=bytes.fromhex(open('$dir/hex').readline().strip())[:-13]; sys.exit(0 if len(b)==159 and zlib.crc32(b[:-4])==int.from_bytes(b[-4:],'little')==$crc else 1)\""
  if python3 -c 'import cryptography' 2>/dev/null; then
    # OpenSSL's CMAC (Python cryptography) over 0x600's data id, the key id, the value and
    # the message.
    check "the requests' tags are OpenSSL's AES-CMAC, key id 0, values 1 and 2" "python3 - '$dir/hex' '$key' <<'PY'
import sys
from cryptography.hazmat.primitives.cmac import CMAC
from cryptography.hazmat.primitives.ciphers import algorithms
key = bytes.fromhex(open(sys.argv[2]).read().strip())
values = []
for line in open(sys.argv[1]):
    b = bytes.fromhex(line.strip())
    message, key_id, value, tag = b[:-13], b[-13:-12], b[-12:-8], b[-8:]
    c = CMAC(algorithms.AES(key)); c.update(bytes([0x00, 0x06]) + key_id + value + message)
    if c.finalize()[:8] != tag or key_id != bytes([0]):
        sys.exit(1)
    values.append(int.from_bytes(value, 'little'))
sys.exit(0 if values == [1, 2] else 1)
PY"
  fi
fi
check "--print-hex: service 01, version 01, five segments" "grep -q '^0101010005' '$dir/hex'"
check "--print-read-back-hex: the read-back request 02, key id 0, value 2" "sed -n 2p '$dir/hex' | grep -q '^020002000000'"
chmod 644 "$key"
"$sim" upload lawnmower --print-hex --key "$key" --freshness "$dir/op.fresh" >"$dir/out" 2>&1
check "a key file others may read: exit 1, named" "[ $? -eq 1 ] && grep -q -- '--key $key' '$dir/out'"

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
check "a CAN interface without --key: exit 2, named" "[ $? -eq 2 ] && grep -q -- '--key FILE and --freshness FILE' '$dir/out'"
chmod 600 "$key"
"$sim" upload lawnmower --bus nocan7 --key "$key" --freshness "$dir/op.fresh" >"$dir/out" 2>&1
check "missing CAN interface: exit 1, named" "[ $? -eq 1 ] && grep -q \"cannot open CAN interface 'nocan7'\" '$dir/out'"
"$sim" upload lawnmower --bus loopback --mission-id 70000 >"$dir/out" 2>&1
check "mission id beyond 16 bits: exit 2" "[ $? -eq 2 ]"
"$sim" upload --help >"$dir/out" 2>&1
check "--help explains the exit codes" "grep -q 'Exit 0 stored and read back equal' '$dir/out'"

# Key rotation (docs/security.md, "Keys"): in this process, then the refusals before a bus.
"$sim" rotate-key --bus loopback >"$dir/out" 2>&1
check "rotate-key on a node in this process: exit 0" "[ $? -eq 0 ]"
check "rotate-key: the node took id 1 and answers under the new key" \
  "grep -q '\"node_key_id\": 1' '$dir/out' && grep -q '\"answers_under_new_key\": true' '$dir/out'"
"$sim" rotate-key --bus nocan7 --key "$key" --freshness "$dir/op.fresh" >"$dir/out" 2>&1
check "rotate-key without --new-key: exit 2, named" "[ $? -eq 2 ] && grep -q -- '--new-key' '$dir/out'"
"$sim" rotate-key --bus nocan7 --key "$key" --freshness "$dir/op.fresh" --new-key "$dir/next.key" >"$dir/out" 2>&1
check "rotate-key, missing CAN interface: exit 1, named, no new key written" \
  "[ $? -eq 1 ] && grep -q \"cannot open CAN interface 'nocan7'\" '$dir/out' && [ ! -e '$dir/next.key' ]"
"$sim" rotate-key --help >"$dir/out" 2>&1
check "rotate-key --help explains the exit codes" "grep -q 'Exit 0 rotated' '$dir/out'"

exit $fail
