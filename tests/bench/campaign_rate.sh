#!/usr/bin/env bash
# Campaign throughput: paper missions per second on this machine (a benchmark: it prints,
# it never fails on a time). Flies the paper spiral N times per autopilot on every CPU, on
# the nominal bench and on the +-30 % / nav-grade one, and prints runs/s from the manifest.
#
#   tests/bench/campaign_rate.sh [--draws N] [--jobs J] [--sim PATH]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
draws=100 jobs="" sim="$root/build/host-release/host_sim/cli/auv-sim"
while [ $# -gt 0 ]; do
  case "$1" in
    --draws) draws=$2; shift 2 ;;
    --jobs) jobs="--jobs $2"; shift 2 ;;
    --sim) sim=$2; shift 2 ;;
    -h|--help) sed -n '2,7p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) echo "error: unknown argument '$1' (try --help)" >&2; exit 2 ;;
  esac
done
[ -x "$sim" ] || { echo "error: $sim not built (cmake --build --preset host-release)" >&2; exit 2; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
for world in nominal pm30-nav-grade; do
  {
    printf '[campaign]\nname = "rate-%s"\ndraws = %d\nscenarios = ["paper-spiral"]\n' "$world" "$draws"
    printf '[[autopilot]]\nname = "ann"\ncontroller = "ann"\n[[autopilot]]\nname = "pid"\ncontroller = "pid"\n'
    printf '[current]\nspeed_mps = 0.25\ndirection_deg = 90\n'
    if [ "$world" != nominal ]; then
      printf '[model_error]\nlevel = "pm30"\n[navigation]\nprofile = "nav-grade"\nlatency_ticks = [0, 1]\n'
    fi
  } >"$dir/$world.toml"
  # shellcheck disable=SC2086
  "$sim" campaign --spec "$dir/$world.toml" --out "$dir/$world" --no-plots --quiet $jobs
  rate=$(sed -n 's/.*"runs_per_s": \([0-9.]*\).*/\1/p' "$dir/$world/manifest.json")
  threads=$(sed -n 's/.*"jobs": \([0-9]*\).*/\1/p' "$dir/$world/manifest.json")
  secs=$(sed -n 's/.*"flying_s": \([0-9.]*\).*/\1/p' "$dir/$world/manifest.json")
  printf '%-16s %5d paper missions in %7.2f s on %d threads: %6.1f missions/s\n' \
    "$world" $((2 * draws)) "$secs" "$threads" "$rate"
done
