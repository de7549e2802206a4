#!/usr/bin/env bash
# Instructions per autopilot step on this machine's x86-64, counted by callgrind
# (deterministic, unlike a timer): autopilot_instructions runs 3000 steps of the recorded
# paper mission inside one function; callgrind collects only there. Prints Ir per step
# and where they go. Target (issue 5): < 20,000 per step.
#
#   tests/bench/callgrind_autopilot.sh <build dir> [adaptive|baseline]
set -euo pipefail
build=${1:?usage: callgrind_autopilot.sh <build dir> [adaptive|baseline]}
kind=${2:-adaptive}
exe=$build/tests/bench/autopilot_instructions
steps=3000
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

valgrind --tool=callgrind --callgrind-out-file="$out/cg.out" \
  --toggle-collect='*measured_steps*' "$exe" "$kind" >/dev/null 2>"$out/log" ||
  { cat "$out/log" >&2; exit 1; }
total=$(sed -n 's/^summary: \([0-9]*\).*/\1/p' "$out/cg.out")
echo "autopilot step ($kind): $((total / steps)) instructions per step ($total over $steps steps)"
echo "where they go (self instructions, callgrind_annotate):"
callgrind_annotate "$out/cg.out" 2>/dev/null | awk '/file:function/ {on = 1; next} on && /^ *[0-9]/' |
  head -n 12 | sed 's/ \[[^]]*\]$//'

