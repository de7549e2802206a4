#!/usr/bin/env bash
# Instructions of the survey range's node-side work on this machine's x86-64, counted by
# callgrind (deterministic): window_instructions runs 200 rounds of each job inside one
# function, the only one callgrind collects (docs/protocol.md, "Survey range").
#
#   tests/bench/callgrind_window.sh <build dir>
set -euo pipefail
build=${1:?usage: callgrind_window.sh <build dir>}
exe=$build/tests/bench/window_instructions
rounds=200
source "$(dirname "${BASH_SOURCE[0]}")/callgrind_rounds.sh"
measure check measured_check "check of a 64-segment mission with 63 corners"
measure window measured_window "window started and moved on once (32 pieces each)"
measure set measured_set "window taken by the guidance (check and corner rounding)"
