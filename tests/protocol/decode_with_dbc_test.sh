#!/usr/bin/env bash
# decode_with_dbc_test.sh SAMPLES DECODER DBC EXPECTED
# Frames from the firmware codec, decoded with docs/auv.dbc by canmatrix (an independent
# DBC reader), with an independent CRC and with an independent AES-CMAC (the cryptography
# package) under the test bus key, must read as the hand-written EXPECTED; under another
# key every seal must read BAD. Exit 77 (skipped) when no python3 with canmatrix and
# cryptography is installed.
set -euo pipefail
samples=$1 decoder=$2 dbc=$3 expected=$4

python=""
for candidate in /usr/bin/python3 "$(command -v python3 || true)"; do
  if [ -n "$candidate" ] &&
    "$candidate" -c 'import canmatrix.formats, cryptography.hazmat.primitives.cmac' >/dev/null 2>&1; then
    python=$candidate
    break
  fi
done
if [ -z "$python" ]; then
  echo "skipped: no python3 with canmatrix and cryptography (Debian: apt-get install" \
    "python3-canmatrix python3-cryptography)"
  exit 77
fi

log=$(mktemp)
key=$(mktemp)
other=$(mktemp)
trap 'rm -f "$log" "$key" "$other"' EXIT
"$samples" > "$log"
echo 4155562d746573742d6275732d6b6579 > "$key"  # tests/support/bus_key.hpp's test key
echo 6f746865722d6b65792d6e6f742d6974 > "$other"
# Drop the time and interface columns; keep only decoded frame lines.
actual=$("$python" "$decoder" --dbc "$dbc" --key "$key" "$log" 2>/dev/null |
  grep -E '^[0-9.]+ can0 ' | cut -d' ' -f3-)
bad=$("$python" "$decoder" --dbc "$dbc" --key "$other" "$log" 2>/dev/null | grep -c 'seal=BAD' || true)
if [ "$bad" != 3 ]; then
  echo "error: under another key $bad of the 3 seals read BAD, not all" >&2
  exit 1
fi
if ! diff -u "$expected" <(printf '%s\n' "$actual"); then
  echo "error: the DBC decodes the codec's frames differently from $expected" >&2
  exit 1
fi
echo "all $(wc -l < "$expected") sample frames decode as expected"
