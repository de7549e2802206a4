#!/usr/bin/env bash
# Instructions per verified frame on the Cortex-M4F and the Cortex-M3 (issue 13 part 2,
# "Cost"): tests/bench/baremetal/rx_bench_main.cpp on QEMU with -icount (each instruction
# 64 ns of virtual time, SysTick counting it, a loop of known length calibrating ticks per
# instruction). Instruction counts, not cycles: a Cortex-M4 at 168 MHz runs about one
# instruction per cycle on this code (no cache, flash wait states aside).
#
#   tests/bench/rx_bench_qemu.sh [<cortex-m4f build dir>] [<cortex-m3 build dir>]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
m4=${1:-$root/build/cortex-m4f}
m3=${2:-$root/build/cortex-m3}

run() {  # run <machine> <image>: "<job> <instructions>" lines
  local out
  out=$(qemu-system-arm -M "$1" -icount shift=6 -nographic -monitor none -serial none \
    -kernel "$2" -semihosting-config enable=on,target=native 2>&1) ||
    { echo "error: $2 failed on $1: $out" >&2; exit 1; }
  awk '$2 == "ticks" { t[$1] = $3; n[$1] = $5; order[++k] = $1 }
       END { c = t["calibration"]; if (!c) exit 1
             for (i = 1; i < k; ++i) printf "%s %.0f\n", order[i], t[order[i]] * 1e6 / c / n[order[i]] }' <<<"$out"
}

declare -A images=([cortex-m4f]="mps2-an386 $m4/tests/embedded/baremetal/auv_rx_bench.elf"
                   [cortex-m3]="mps2-an385 $m3/tests/embedded/baremetal/auv_rx_bench.elf")
printf '%-22s %12s %12s\n' "instructions per" "Cortex-M4F" "Cortex-M3"
declare -A result
for cpu in cortex-m4f cortex-m3; do
  read -r machine image <<<"${images[$cpu]}"
  if [ ! -f "$image" ]; then
    echo "error: $image missing (build it: cmake --build --preset $cpu --target auv_rx_bench)" >&2
    exit 1
  fi
  while read -r job n; do result[$cpu.$job]=$n; done < <(run "$machine" "$image")
done
for job in aes_block cmac_12_bytes nav_group_sealed nav_group_verified frames_verified; do
  printf '%-22s %12s %12s\n' "$job" "${result[cortex-m4f.$job]}" "${result[cortex-m3.$job]}"
done
