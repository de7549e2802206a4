#!/bin/busybox sh
# PID 1 of the HIL VM (busybox ash): mounts, loads the SocketCAN modules, brings vcan0 up,
# runs /hil/guest-jobs.sh, writes /out as a tar archive onto the raw virtio disk /dev/vda
# (no file system, so no mkfs and no fs module), and powers off.
#
# Every step reports on the serial console as "hil: ..."; the host reads the archive even
# when a run failed, so the failure's logs come back. PID 1 must never exit (the kernel
# would panic; with panic=-1 that reboots and -no-reboot ends QEMU, which is the fallback).

/bin/busybox mkdir -p /usr/sbin /sbin
/bin/busybox --install -s /bin
export PATH=/bin:/usr/bin
export HOME=/ TERM=dumb

mount -t proc proc /proc
mount -t sysfs sysfs /sys
mount -t devtmpfs devtmpfs /dev
# No tmpfs on /tmp: the root file system is RAM already, and the scenario files may sit
# under /tmp (their absolute host path, see build-initramfs).
mkdir -p /tmp

uptime_s() { cut -d' ' -f1 /proc/uptime; }
say() { echo "hil: $*"; }

say "init at $(uptime_s) s (kernel $(uname -r), $(nproc) cpus)"
echo "boot_s=$(uptime_s)" >/out/guest.env

finish() {
  say "writing results ($(du -sk /out | cut -f1) KiB)"
  if [ -b /dev/vda ]; then
    tar -c -f /dev/vda -C /out . && sync && say "results written"
  else
    say "no /dev/vda: results lost"
  fi
  say "power off at $(uptime_s) s"
  poweroff -f
  sleep 5
  reboot -f
}

fatal() { say "FATAL: $*"; echo "fatal=$*" >>/out/guest.env; finish; }

while read -r m; do
  insmod "/lib/modules/$m.ko" || fatal "insmod $m failed"
done </lib/modules/load-order

# The result disk appears once virtio_blk has probed the PCI device.
i=0
while [ ! -b /dev/vda ] && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
[ -b /dev/vda ] || fatal "virtio disk /dev/vda did not appear"

ip link add dev vcan0 type vcan || fatal "ip link add vcan0 failed"
ip link set up vcan0 || fatal "ip link set up vcan0 failed"
# Generous socket receive buffers so candump, a bystander, cannot drop frames when the
# emulated CPUs are busy with the two programs under test (it reports drops with -d anyway).
sysctl -q -w net.core.rmem_max=67108864 || say "warning: could not raise net.core.rmem_max"
say "vcan0 up at $(uptime_s) s"

. /hil/config.sh
. /hil/guest-jobs.sh
echo "jobs_done_s=$(uptime_s)" >>/out/guest.env
finish
