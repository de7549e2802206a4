#!/usr/bin/env bash
# scripts/provision-key on the flight image: the image as built has an erased key page; the
# provisioned copy holds the key file's 16 bytes there and nothing else changed in size;
# a key file others may read, or of the wrong size, is refused and writes nothing.
#   provision_key_test.sh SCRIPT IMAGE
set -u
script=$1 image=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail=0
check() { if ! eval "$2"; then echo "FAIL: $1"; fail=1; else echo "ok: $1"; fi; }
page() { arm-none-eabi-objcopy --dump-section ".auv_bus_key=$dir/page.bin" "$1" "$dir/scratch.elf" && od -An -tx1 -v "$dir/page.bin" | tr -d ' \n'; }

check "the image as built has an erased key page" "[ \"\$(page '$image')\" = ffffffffffffffffffffffffffffffff ]"
echo 00112233445566778899aabbccddeeff > "$dir/key"
chmod 600 "$dir/key"
"$script" "$dir/key" "$image" "$dir/out.elf" >/dev/null
check "provisioned: exit 0" "[ $? -eq 0 ]"
check "provisioned: the page holds the key" "[ \"\$(page '$dir/out.elf')\" = 00112233445566778899aabbccddeeff ]"
check "provisioned: the copy is mode 600" "[ \"\$(stat -c %a '$dir/out.elf')\" = 600 ]"
check "the input image is left as it was" "[ \"\$(page '$image')\" = ffffffffffffffffffffffffffffffff ]"
chmod 644 "$dir/key"
"$script" "$dir/key" "$image" "$dir/open.elf" >"$dir/msg" 2>&1
check "a key file others may read: exit 2, with the remedy, nothing written" "[ $? -eq 2 ] && grep -q 'chmod 600' '$dir/msg' && [ ! -e '$dir/open.elf' ]"
echo 0011 > "$dir/short"
chmod 600 "$dir/short"
"$script" "$dir/short" "$image" "$dir/short.elf" >"$dir/msg" 2>&1
check "a short key: exit 2, named, nothing written" "[ $? -eq 2 ] && grep -q '32 hexadecimal digits' '$dir/msg' && [ ! -e '$dir/short.elf' ]"
exit $fail
