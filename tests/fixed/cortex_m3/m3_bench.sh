#!/usr/bin/env bash
# Instructions per autopilot step on the Cortex-M3 (QEMU mps2-an385 with -icount: each
# guest instruction is 64 ns of virtual time, SysTick counts it at 25 MHz, a loop of known
# length calibrates ticks per instruction): the fixed-point core and the float core in
# soft float, adaptive and baseline, 3000 steps of the recorded paper mission. Then the
# code size of the core in each image (functions of auv::core::fx / fixed vs auv::core::fl
# plus the soft-float helpers and float libm it pulls in). docs/fixed-point.md keeps both.
#
#   tests/fixed/cortex_m3/m3_bench.sh [<cortex-m3 build dir>] [<cortex-m4f build dir>]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
m3=${1:-$root/build/cortex-m3}
m4=${2:-$root/build/cortex-m4f}
nav=$root/tests/embedded/data/paper_spiral_nav.bin
dir=$m3/tests/fixed/cortex_m3

bench() {  # bench <image>: "<kind> <instructions per step>" lines
  qemu-system-arm -M mps2-an385 -icount shift=6 -nographic -monitor none -serial none \
    -kernel "$1" -semihosting-config enable=on,target=native,arg=bench,arg="$nav" 2>&1 |
    awk '/ ticks / { printf "%s %.0f\n", $1, $3 * (3000 * 2000) / $5 / 3000 }'
}

echo "instructions per autopilot step on the Cortex-M3 (3000 steps, QEMU -icount):"
printf '  %-10s %14s %24s\n' "step" "fixed point" "float (soft-float)"
paste <(bench "$dir/auv_fixed_bench_m3.elf") <(bench "$dir/auv_float_bench_m3.elf") |
  awk '{ printf "  %-10s %14d %24d   (float / fixed %.1f)\n", $1, $2, $4, $4 / $2 }'

# Bytes of code and constants of an image by kind: the core's own functions, the soft-float
# helpers and float libm functions it pulls in, the rest (start-up, semihosting, libc).
sizes() {
  arm-none-eabi-nm -C -S --size-sort "$1" | python3 -c '
import re, sys
support = re.compile(r"^(__aeabi_[fdcil]|__(add|sub|mul|div|neg|eq|ne|lt|le|gt|ge|unord|cmp|fix|"
                     r"float|extend|trunc)[a-z]*[sd]f|__ieee754|__kernel_|__math_|__fpclassify|"
                     r"two_over_pi|npio2_hw|(sin|cos|tan|atan|atan2|exp|log|sqrt|fmod|floor|"
                     r"scalbn|fabs|copysign)f?$)")
kinds = {"core": 0, "float support": 0, "other": 0}
for line in sys.stdin:
    parts = line.rstrip("\n").split(" ", 3)
    if len(parts) < 4 or parts[2] not in "tTrRwW":
        continue
    size, name = int(parts[1], 16), parts[3]
    if re.match(r"^auv::core::(fx|fl|fixed)::", name):
        kinds["core"] += size
    elif support.match(name):
        kinds["float support"] += size
    else:
        kinds["other"] += size
print("%8d core %8d float support %8d other" % (kinds["core"], kinds["float support"], kinds["other"]))
'
}
echo "code and constants by kind [bytes] (nm sizes):"
printf '  %-46s %s\n' "fixed point, Cortex-M3 (auv_fixed_core_m3)" "$(sizes "$dir/auv_fixed_core_m3.elf")"
printf '  %-46s %s\n' "float, Cortex-M3 soft-float (bad_float_core_m3)" "$(sizes "$dir/bad_float_core_m3.elf")"
if [ -f "$m4/firmware/app/baremetal/auv_replay_m4.elf" ]; then
  printf '  %-46s %s\n' "float, Cortex-M4F hard-float (auv_replay_m4)" \
    "$(sizes "$m4/firmware/app/baremetal/auv_replay_m4.elf")"
fi
echo "whole images (arm-none-eabi-size: text data bss):"
for elf in "$dir/auv_fixed_core_m3.elf" "$dir/bad_float_core_m3.elf" \
  "$m4/firmware/app/baremetal/auv_replay_m4.elf"; do
  [ -f "$elf" ] && arm-none-eabi-size "$elf" | tail -1 | awk -v n="$(basename "$elf")" '{ printf "  %-22s %8d %6d %6d\n", n, $1, $2, $3 }'
done
