# The runs inside the HIL VM, sourced by /init after vcan0 is up and /hil/config.sh is read.
# Each run leaves /out/NAME/: candump.log, the programs' stdout/stderr, run.env (exit codes,
# wall time from /proc/uptime) and, for mission runs, auv-sim's log.csv and summary.json.
# The host (tests/hil/check) judges the results; here nothing is decided, only recorded.
#
# Settings from config.sh (written by tests/hil/run):
#   HIL_RUNS          which runs, in order (selftest inprocess lockstep navcut realtime)
#   HIL_SIM_OPTS      auv-sim mission options shared with the host reference run
#   HIL_SIM_BUS       auv-sim options that put it on vcan0
#   HIL_FW_SYNC       auv-fw options for lockstep;  HIL_FW_RT: for real time
#   HIL_NAVCUT_OPTS   auv-sim options that cut navigation
#   HIL_ABORT_OPTS    auv-sim options that cut navigation long enough for the abort
#   HIL_RT_SIM_OPTS   auv-sim options of the real-time run (with --tick realtime)
#   HIL_LAWNMOWER_OPTS auv-sim mission options of the uploaded-mission run
#   HIL_GARBAGE_OPTS  can-garbage options of the run under garbage
#   HIL_ATTACK_OPTS   can-attack options of the run under replay and forgery
#   HIL_LIMIT_S       the longest any one run may take (busybox timeout)

# Each sender is pinned to one CPU. vcan hands every frame to netif_rx(), which queues it on
# the per-CPU backlog of the CPU the sender runs on; a sender that migrates between two
# sends can have its frames delivered out of order (the selftest counts it unpinned). The
# lockstep protocol relies on each program's frames arriving in the order it sent them
# (NAV before SYNC; ACT, TLM, NODE_STATUS), as they would on a real bus.
SIM_CPU="taskset -c 0"
FW_CPU="taskset -c 1"
[ "$(nproc)" -ge 2 ] || FW_CPU="taskset -c 0"

# run_env DIR KEY=VALUE...: append to DIR/run.env.
run_env() { d=$1; shift; for kv in "$@"; do echo "$kv" >>"$d/run.env"; done; }

bus_log_start() {
  # 64 MiB of receive buffer, all that rmem_max allows: under emulation candump falls
  # seconds behind a 20 % garbage load, and its socket holds the backlog.
  dump_log="$1/candump.log"
  candump -L -r 67108864 vcan0 >"$dump_log" 2>"$1/candump.err" &
  dump_pid=$!
  # candump must have bound its socket before the first frame; it has no ready signal.
  sleep 0.3
}
bus_log_stop() {
  # Frames already queued in candump's socket must reach the file before it stops: at the
  # end of the garbage run ~50,000 frames (an eighth of them) were still queued when a fixed
  # 0.3 s wait ended, and were lost with the socket. So wait until the log has stopped
  # growing for a second (at most 120 s), then SIGINT (candump leaves its loop and exits
  # normally, flushing stdout).
  prev=-1
  still=0
  i=0
  while [ $i -lt 1200 ]; do
    n=$(wc -l <"$dump_log")
    if [ "$n" = "$prev" ]; then
      still=$((still + 1))
      [ $still -ge 10 ] && break
    else
      still=0
      prev=$n
    fi
    sleep 0.1
    i=$((i + 1))
  done
  kill -INT "$dump_pid" 2>/dev/null
  wait "$dump_pid" 2>/dev/null
}

# The bus key of the run (tests/hil/run), and each program's freshness file in the run's
# directory: every run starts both sides without history, as the in-process reference does.
fw_start() {
  $FW_CPU /hil/auv-fw $2 --key /hil/bus.key --freshness "$1/fw.fresh" >"$1/fw.out" 2>"$1/fw.err" &
  fw_pid=$!
  # auv-fw must be listening before the simulator's first SYNC.
  sleep 0.5
  kill -0 "$fw_pid" 2>/dev/null || say "warning: auv-fw exited at start ($(cat "$1/fw.err" | head -n 3))"
}
# fw_stop DIR: SIGINT (auv-fw prints its statistics and exits), SIGKILL after 10 s.
fw_stop() {
  kill -INT "$fw_pid" 2>/dev/null
  i=0
  while kill -0 "$fw_pid" 2>/dev/null && [ $i -lt 100 ]; do sleep 0.1; i=$((i + 1)); done
  if kill -0 "$fw_pid" 2>/dev/null; then
    say "auv-fw ignored SIGINT; killing it"
    kill -KILL "$fw_pid"
  fi
  wait "$fw_pid"
  run_env "$1" "fw_rc=$?"
}

# sim_run DIR ARGS: auv-sim mission in the foreground, bounded by HIL_LIMIT_S.
sim_run() {
  t0=$(uptime_s)
  case " $2 " in
    *" --bus "*) credentials="--key /hil/bus.key --freshness $1/sim.fresh" ;;
    *) credentials="" ;;  # in the guest's process: a key made for the run
  esac
  timeout "$HIL_LIMIT_S" $SIM_CPU /hil/auv-sim mission $2 $credentials --out "$1" \
    >"$1/sim.out" 2>"$1/sim.err"
  rc=$?
  t1=$(uptime_s)
  run_env "$1" "sim_rc=$rc" "sim_start_s=$t0" "sim_end_s=$t1"
  say "  auv-sim exit $rc after $(echo "$t1 $t0" | awk '{ printf "%.2f", $1 - $2 }') s"
}

# bus_mission NAME FW_ARGS SIM_ARGS: candump, auv-fw and auv-sim on vcan0.
bus_mission() {
  d=/out/$1
  mkdir -p "$d"
  say "run $1: auv-fw $2 / auv-sim mission $3"
  bus_log_start "$d"
  fw_start "$d" "$2"
  sim_run "$d" "$3"
  fw_stop "$d"
  bus_log_stop
  say "  $(wc -l <"$d/candump.log") frames on the bus"
}

# selftest: vcan0 and candump work, independently of the programs under test. cangen sends
# 100 frames with an incrementing payload; all 100 must be in the log. Then an unprivileged
# user sends one frame (CAN_RAW needs no capability) and tries to take vcan0 down (that needs
# CAP_NET_ADMIN and must fail): docs/hil.md states both.
run_selftest() {
  d=/out/selftest
  mkdir -p "$d"
  say "run selftest: cangen -> vcan0 -> candump"
  bus_log_start "$d"
  $SIM_CPU cangen vcan0 -I 7FF -L 8 -D i -g 1 -n 100
  run_env "$d" "cangen_rc=$?"
  cansend vcan0 '123#DEADBEEF'
  run_env "$d" "cansend_rc=$?"
  su -s /bin/sh hil -c "cansend vcan0 '124#0000C0DE'" >"$d/user.out" 2>&1
  run_env "$d" "user_cansend_rc=$?"
  su -s /bin/sh hil -c "ip link set down vcan0" >>"$d/user.out" 2>&1
  run_env "$d" "user_link_down_rc=$?"
  bus_log_stop
  say "  $(wc -l <"$d/candump.log") frames logged (102 sent)"
  # The reordering probe: 300 frames from a sender that is free to migrate (1 ms apart, so
  # it sleeps and may wake on the other CPU). Only counted, not judged: it shows why the
  # programs under test are pinned.
  mkdir -p "$d/unpinned"
  bus_log_start "$d/unpinned"
  cangen vcan0 -I 7FE -L 8 -D i -g 1 -n 300
  bus_log_stop
  # How fast vcan0 moves frames under emulation, as a yardstick for the lockstep speed:
  # 20000 frames as fast as cangen can write them (poll on ENOBUFS), candump logging.
  mkdir -p "$d/flood"
  bus_log_start "$d/flood"
  t0=$(uptime_s)
  $SIM_CPU cangen vcan0 -I 155 -L 8 -D i -g 0 -p 10 -n 20000
  t1=$(uptime_s)
  bus_log_stop
  run_env "$d" "flood_frames=20000" "flood_start_s=$t0" "flood_end_s=$t1" \
    "flood_logged=$(wc -l <"$d/flood/candump.log")"
  say "  flood: 20000 frames in $(echo "$t1 $t0" | awk '{ printf "%.2f", $1 - $2 }') s"
}

# inprocess: the simulator's default in-process run, inside the VM. Equal to the host's run
# means the emulated CPU computes the same floating point; then any difference of the vcan
# run is the bus's doing.
run_inprocess() {
  d=/out/inprocess
  mkdir -p "$d"
  say "run inprocess: auv-sim mission $HIL_SIM_OPTS"
  sim_run "$d" "$HIL_SIM_OPTS"
}

run_lockstep() { bus_mission lockstep "$HIL_FW_SYNC" "$HIL_SIM_OPTS $HIL_SIM_BUS"; }

# garbage: the lockstep mission with a stranger on vcan0: can-garbage sends one tick's worth
# of garbage (20 % of 500 kbit/s for 100 ms) for every SYNC it sees. Not pinned, but
# SCHED_FIFO: the tick's garbage goes out as soon as its SYNC is on the bus, and the
# programs under test wait for it (without it the two emulated CPUs let the lockstep outrun
# the stranger: a third of the ticks got none in one trial).
run_garbage() {
  stranger_mission garbage garbage /hil/can-garbage $HIL_GARBAGE_OPTS --priority 50
}

# stranger_mission NAME TOOL COMMAND...: the lockstep mission with COMMAND on vcan0 from just
# before the simulator starts until it ends; COMMAND's output in TOOL.out and TOOL.err, its
# exit status as TOOL_rc in run.env.
stranger_mission() {
  d=/out/$1
  tool=$2
  shift 2
  mkdir -p "$d"
  say "run $(basename "$d"): $* / auv-fw $HIL_FW_SYNC / auv-sim mission"
  bus_log_start "$d"
  fw_start "$d" "$HIL_FW_SYNC"
  "$@" >"$d/$tool.out" 2>"$d/$tool.err" &
  stranger_pid=$!
  sleep 0.3
  sim_run "$d" "$HIL_SIM_OPTS $HIL_SIM_BUS"
  kill -INT "$stranger_pid" 2>/dev/null
  wait "$stranger_pid"
  run_env "$d" "${tool}_rc=$?"
  fw_stop "$d"
  bus_log_stop
  say "  $(wc -l <"$d/candump.log") frames on the bus; $(cat "$d/$tool.out")"
}
# attack: the lockstep mission again, both programs going on from the lockstep run's
# freshness files (as a vehicle would after a reboot), with can-attack on vcan0: for every
# SYNC it plays back the next recorded group of each stream of the lockstep run
# (/out/lockstep/candump.log: commands, navigation, the node's outputs), sends a forged
# command group and a forged node-output group (random tags) and two error frames
# (CAN_ERR_FLAG). SCHED_FIFO, as can-garbage, so a tick's frames go out at its SYNC.
run_attack() {
  mkdir -p /out/attack
  cp /out/lockstep/fw.fresh /out/attack/fw.fresh 2>/dev/null || say "warning: no freshness file of auv-fw in /out/lockstep"
  cp /out/lockstep/sim.fresh /out/attack/sim.fresh 2>/dev/null || say "warning: no freshness file of auv-sim in /out/lockstep"
  stranger_mission attack attack /hil/can-attack $HIL_ATTACK_OPTS --replay /out/lockstep/candump.log --priority 50
}

# lawnmower: a path auv-fw does not have built in, uploaded by auv-sim over vcan0 before RUN
# (its own ISO-TP over CAN_RAW, docs/protocol.md "Missions"), then flown in lockstep.
run_lawnmower() { bus_mission lawnmower "$HIL_FW_SYNC" "$HIL_LAWNMOWER_OPTS $HIL_SIM_BUS"; }

# isotp: the same mission uploaded through the Linux kernel's CAN_ISOTP sockets (can-utils'
# isotpsend / isotprecv, padded to 8 bytes with 0xCC and checking the node's padding), then
# read back: an implementation that is not ours against the node's receiver and sender.
run_isotp() {
  d=/out/isotp
  mkdir -p "$d"
  say "run isotp: kernel CAN_ISOTP upload and read-back of the lawnmower to auv-fw"
  bus_log_start "$d"
  fw_start "$d" "$HIL_FW_SYNC"
  # The two requests, sealed under the run's key with the first two values of a new
  # transfer stream (auv-fw starts on a new freshness file too): the upload, the read-back.
  /hil/auv-sim upload lawnmower --print-hex --print-read-back-hex --key /hil/bus.key \
    --freshness "$d/operator.fresh" >"$d/upload.hex" 2>"$d/upload.err"
  # One isotprecv per answer: it prints the message and exits (a killed one loses what its
  # stdout buffer held), bound before the request goes out.
  : >"$d/answers.txt"
  for request in upload readback; do
    isotprecv -s 600 -d 608 -p CC:CC -P a vcan0 >>"$d/answers.txt" 2>>"$d/recv.err" &
    recv_pid=$!
    sleep 0.3
    if [ "$request" = upload ]; then
      sed -n 1p "$d/upload.hex" | sed 's/../& /g' | isotpsend -s 600 -d 608 -p CC:CC -P a vcan0 2>"$d/send1.err"
      run_env "$d" "send_upload_rc=$?"
    else
      sed -n 2p "$d/upload.hex" | sed 's/../& /g' | isotpsend -s 600 -d 608 -p CC:CC -P a vcan0 2>"$d/send2.err"
      run_env "$d" "send_readback_rc=$?"
    fi
    i=0
    while kill -0 "$recv_pid" 2>/dev/null && [ $i -lt 50 ]; do sleep 0.1; i=$((i + 1)); done
    kill "$recv_pid" 2>/dev/null
    wait "$recv_pid" 2>/dev/null
  done
  fw_stop "$d"
  bus_log_stop
  say "  $(wc -l <"$d/answers.txt") answers; $(wc -l <"$d/candump.log") frames on the bus"
}

# rotate: the node's next bus key (docs/security.md, "Keys"). auv-fw on a copy of the run's
# key file (it rewrites it), auv-sim rotate-key makes the new key and sends it wrapped under
# the old; then an upload under the old key (no answer: another key's), one under the new
# key (stored), and auv-fw restarted on its rewritten key file takes an upload under the new
# key again (the rotated key outlived the reboot).
run_rotate() {
  d=/out/rotate
  mkdir -p "$d"
  say "run rotate: auv-sim rotate-key to auv-fw, uploads under the old and the new key, a restart"
  cp /hil/bus.key "$d/fw.key" && chmod 600 "$d/fw.key"
  bus_log_start "$d"
  fw_args="--bus vcan0 --tick sync --key $d/fw.key --freshness $d/fw.fresh"
  $FW_CPU /hil/auv-fw $fw_args >"$d/fw.out" 2>"$d/fw.err" &
  fw_pid=$!
  sleep 0.5
  /hil/auv-sim rotate-key --bus vcan0 --key /hil/bus.key --freshness "$d/op.fresh" \
    --new-key "$d/new.key" >"$d/rotate.json" 2>"$d/rotate.err"
  run_env "$d" "rotate_rc=$?"
  /hil/auv-sim upload lawnmower --bus vcan0 --key /hil/bus.key --freshness "$d/op.fresh" \
    --attempts 2 --timeout-s 1 >"$d/old.json" 2>"$d/old.err"
  run_env "$d" "old_key_upload_rc=$?"
  /hil/auv-sim upload lawnmower --bus vcan0 --key "$d/new.key" --freshness "$d/op.fresh" \
    >"$d/new.json" 2>"$d/new.err"
  run_env "$d" "new_key_upload_rc=$?"
  fw_stop "$d"
  mv "$d/fw.out" "$d/fw1.out"
  $FW_CPU /hil/auv-fw $fw_args >"$d/fw.out" 2>"$d/fw2.err" &
  fw_pid=$!
  sleep 0.5
  /hil/auv-sim upload lawnmower --bus vcan0 --key "$d/new.key" --freshness "$d/op.fresh" \
    >"$d/rebooted.json" 2>"$d/rebooted.err"
  run_env "$d" "rebooted_upload_rc=$?"
  fw_stop "$d"
  mv "$d/fw.out" "$d/fw2.out"
  bus_log_stop
  run_env "$d" "fw_key_mode=$(stat -c %a "$d/fw.key")"
  cmp -s "$d/fw.key" "$d/new.key"
  run_env "$d" "fw_key_is_new_key=$?"
  say "  $(wc -l <"$d/candump.log") frames on the bus"
}

# fixedcore: the paper mission with the fixed-point core behind the node, auv-fw --core fixed
# over vcan0 (issue 12), against the host's in-process run of the same core.
run_fixedcore() { bus_mission fixedcore "$HIL_FW_SYNC --core fixed" "$HIL_SIM_OPTS --core fixed $HIL_SIM_BUS"; }

run_navcut() { bus_mission navcut "$HIL_FW_SYNC" "$HIL_SIM_OPTS $HIL_SIM_BUS $HIL_NAVCUT_OPTS"; }
# abort: navigation cut for longer than the node's navigation-lost monitor allows (10 s in
# failsafe): the node aborts and flies its open-loop ascent to the surface (issue 12).
run_abort() { bus_mission abort "$HIL_FW_SYNC" "$HIL_SIM_OPTS $HIL_SIM_BUS $HIL_ABORT_OPTS"; }
run_realtime() { bus_mission realtime "$HIL_FW_RT" "$HIL_RT_SIM_OPTS $HIL_SIM_BUS"; }

for run in $HIL_RUNS; do
  "run_$run"
done
