#!/usr/bin/env bash
# decode_with_dbc_test.sh SAMPLES DECODER DBC EXPECTED
# Frames from the firmware codec, decoded with docs/auv.dbc by canmatrix (an independent
# DBC reader) and with an independent CRC, must read as the hand-written EXPECTED.
# Exit 77 (skipped) when no python3 with canmatrix is installed.
set -euo pipefail
samples=$1 decoder=$2 dbc=$3 expected=$4

python=""
for candidate in /usr/bin/python3 "$(command -v python3 || true)"; do
  if [ -n "$candidate" ] && "$candidate" -c 'import canmatrix.formats' >/dev/null 2>&1; then
    python=$candidate
    break
  fi
done
if [ -z "$python" ]; then
  echo "skipped: no python3 with canmatrix (Debian: apt-get install python3-canmatrix)"
  exit 77
fi

log=$(mktemp)
trap 'rm -f "$log"' EXIT
"$samples" > "$log"
# Drop the time and interface columns; keep only decoded frame lines.
actual=$("$python" "$decoder" --dbc "$dbc" "$log" 2>/dev/null | grep -E '^[0-9.]+ can0 ' |
  cut -d' ' -f3-)
if ! diff -u "$expected" <(printf '%s\n' "$actual"); then
  echo "error: the DBC decodes the codec's frames differently from $expected" >&2
  exit 1
fi
echo "all $(wc -l < "$expected") sample frames decode as expected"
