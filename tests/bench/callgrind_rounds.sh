# Sourced by the callgrind_*.sh scripts whose program runs `rounds` rounds of a job inside
# one function: callgrind collects only there (--toggle-collect), and the count is
# deterministic. Needs exe and rounds set; makes a temporary folder, removed on exit.
#
#   measure JOB FUNCTION WHAT    prints "JOB  N instructions per WHAT"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
measure() {
  valgrind --tool=callgrind --callgrind-out-file="$out/$1.out" --toggle-collect="*$2*" \
    "$exe" "$1" >/dev/null 2>"$out/$1.log" || { cat "$out/$1.log" >&2; exit 1; }
  local total
  total=$(sed -n 's/^summary: \([0-9]*\).*/\1/p' "$out/$1.out")
  printf '%-10s %9d instructions per %s\n' "$1" $((total / rounds)) "$3"
}
