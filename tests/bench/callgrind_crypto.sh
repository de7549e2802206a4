#!/usr/bin/env bash
# Instructions of firmware/crypto on this machine's x86-64, counted by callgrind
# (deterministic): crypto_instructions runs 1000 rounds of each job inside one function, the
# only one callgrind collects. Prints instructions per round (docs/security.md, "Cost").
#
#   tests/bench/callgrind_crypto.sh <build dir>
set -euo pipefail
build=${1:?usage: callgrind_crypto.sh <build dir>}
exe=$build/tests/bench/crypto_instructions
rounds=1000
source "$(dirname "${BASH_SOURCE[0]}")/callgrind_rounds.sh"
measure expand measured_expand "key expansion (and one block)"
measure block measured_block "AES-128 block"
measure cmac12 measured_cmac12 "AES-CMAC of 12 bytes (one verified frame)"
measure cmac96 measured_cmac96 "AES-CMAC of 96 bytes (a group of nine frames)"
measure unwrap measured_unwrap "unwrap of a 128-bit key"
