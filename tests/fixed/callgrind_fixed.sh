#!/usr/bin/env bash
# Instructions per autopilot step, fixed-point core beside the float core, on this
# machine's x86-64, counted by callgrind (deterministic): the same 3000 steps of the
# recorded paper mission after 200 warm-up steps (tests/bench/callgrind_autopilot.sh is the
# float one alone). docs/fixed-point.md keeps the numbers.
#
#   tests/fixed/callgrind_fixed.sh <host build dir>
set -euo pipefail
build=${1:?usage: callgrind_fixed.sh <host build dir>}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
nav=$root/tests/embedded/data/paper_spiral_nav.bin
steps=3000
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT

count() {  # count <name> <command...>: Ir per step inside measured_steps
  local name=$1
  shift
  valgrind --tool=callgrind --callgrind-out-file="$out/$name.out" \
    --toggle-collect='*measured_steps*' "$@" >/dev/null 2>"$out/$name.log" ||
    { cat "$out/$name.log" >&2; exit 1; }
  local total
  total=$(sed -n 's/^summary: \([0-9]*\).*/\1/p' "$out/$name.out")
  echo "$((total / steps))"
}

printf '%-10s %12s %12s %8s\n' "step" "float [Ir]" "fixed [Ir]" "fixed/float"
for kind in adaptive baseline; do
  fl=$(count "float-$kind" "$build/tests/bench/autopilot_instructions" "$kind")
  fx=$(count "fixed-$kind" "$build/tests/fixed/fixed_instructions" "$nav" "$kind")
  printf '%-10s %12d %12d %8s\n' "$kind" "$fl" "$fx" "$(awk -v a="$fx" -v b="$fl" 'BEGIN { printf "%.2f", a / b }')"
done
echo "where the fixed-point adaptive step goes (self instructions, callgrind_annotate):"
callgrind_annotate "$out/fixed-adaptive.out" 2>/dev/null |
  awk '/file:function/ {on = 1; next} on && /^ *[0-9]/' | head -n 12 | sed 's/ \[[^]]*\]$//'
