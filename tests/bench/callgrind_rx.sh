#!/usr/bin/env bash
# Instructions of the receive side on this machine's x86-64, counted by callgrind
# (deterministic): rx_instructions runs 1000 rounds of each job inside one function, the
# only one callgrind collects. Prints instructions per round (docs/protocol.md, "Cost").
#
#   tests/bench/callgrind_rx.sh <build dir>
set -euo pipefail
build=${1:?usage: callgrind_rx.sh <build dir>}
exe=$build/tests/bench/rx_instructions
rounds=1000
source "$(dirname "${BASH_SOURCE[0]}")/callgrind_rounds.sh"
measure verify measured_verify "frame (stateless checks of one NAV frame)"
measure nav_group measured_groups "tick (SYNC, six NAV, NAV_SEAL held, matched, released)"
measure node_group measured_groups "tick (ACT, six TLM, NODE_STATUS, NODE_SEAL)"
measure encode measured_encode "tick (sender: seven NAV-group frames encoded, no seal)"
measure seal measured_seal "tick (sender: seven NAV-group frames encoded and sealed)"
measure garbage measured_garbage "garbage frame (the bus_garbage mix, 30 % forged)"
