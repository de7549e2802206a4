# shellcheck shell=bash
# A one-node Slurm cluster on this machine, for tests and for trying scripts/campaign-slurm.
# Source it, do not run it (scripts/slurm-local is the command-line front end).
#
#   slurm_cluster_start DIR    start munged, slurmctld and slurmd with everything in DIR
#                              (created; must be absent or empty); exports SLURM_CONF and
#                              AUV_SLURM_CLUSTER_DIR; returns once the node is idle
#   slurm_cluster_stop [DIR]   cancel the jobs, stop the three daemons by their pids, wait
#                              for them to exit (SIGKILL after 20 s); DIR defaults to the last
#                              started one. Safe to call twice and from an EXIT trap
#   slurm_cluster_status [DIR] which daemons run, sinfo, squeue
#
# What DIR holds: slurm.conf (this host as the only node, 127.0.0.1, proctrack/linuxproc,
# task/none, select/cons_tres with CR_CPU, no accounting, two free TCP ports), an empty
# plugstack.conf, munge/ (its own key, socket, pid, seed and log: the machine's own munge,
# /etc/munge and /run/munge, is never used), state/ (StateSaveLocation), spool/
# (SlurmdSpoolDir), log/ (slurmctld.log, slurmd.log), pids/ (the daemons' pids as started,
# kept after the daemons remove their own pid files) and env (`. DIR/env` sets SLURM_CONF
# for sbatch, squeue, scontrol).
#
# Needs root (slurmd runs jobs as their users) and the packages AUV_SLURM_PACKAGES (installed
# when missing). No systemd, no cgroups: proctrack/linuxproc and task/none need neither.
# Environment read by slurm_cluster_start:
#   AUV_SLURM_CPUS            CPUs of the node (default: nproc)
#   AUV_SLURM_MAX_ARRAY_SIZE  MaxArraySize (default: Slurm's, 1001)

if ! declare -F ensure_apt_packages >/dev/null; then
  # shellcheck source=scripts/lib/common.sh
  source "$(dirname "${BASH_SOURCE[0]}")/common.sh"
fi

# _slurm_cluster_free_port: a TCP port in 20000-32767 that no socket on this machine uses
# (read from /proc/net/tcp and tcp6, so no ss or netstat needed).
_slurm_cluster_free_port() {
  local used="" port tries local_addr
  # second field: local address as HEXADDR:HEXPORT
  while read -r _ local_addr _; do
    [[ $local_addr == *:* ]] || continue
    used+="$((16#${local_addr##*:}))"$'\n'
  done < <(tail -q -n +2 /proc/net/tcp /proc/net/tcp6 2>/dev/null)
  for tries in $(seq 1 200); do
    port=$((20000 + RANDOM % 12768))
    if ! grep -qx "$port" <<<"$used" && [ "$port" != "${_slurm_cluster_port_taken:-}" ]; then
      echo "$port"
      return 0
    fi
  done
  echo "error: no free TCP port found in 20000-32767 after $tries tries" >&2
  return 1
}

# _slurm_cluster_alive PIDFILE NAME: is the process in PIDFILE still the daemon NAME?
# (The name check guards against a pid reused by another process.)
_slurm_cluster_alive() {
  local pid
  [ -s "$1" ] || return 1
  pid=$(<"$1")
  [ -r "/proc/$pid/comm" ] && [ "$(<"/proc/$pid/comm")" = "$2" ]
}

# _slurm_cluster_wait_for SECONDS WHAT CMD...: poll CMD every 0.2 s until it succeeds.
_slurm_cluster_wait_for() {
  local deadline=$((SECONDS + $1)) what=$2
  shift 2
  until "$@" >/dev/null 2>&1; do
    if [ $SECONDS -ge $deadline ]; then
      echo "error: $what did not happen within the time allowed" >&2
      return 1
    fi
    sleep 0.2
  done
}

# _slurm_cluster_record_pid DIR NAME PIDFILE: copy the daemon's pid (once it has written it)
# to DIR/pids/NAME.
_slurm_cluster_record_pid() {
  local dir=$1 name=$2 pidfile=$3
  if ! _slurm_cluster_wait_for 15 "$name writing $pidfile" test -s "$pidfile"; then
    return 1
  fi
  cp "$pidfile" "$dir/pids/$name"
}

_slurm_cluster_node_idle() {
  local state
  state=$(SLURM_CONF="$1/slurm.conf" sinfo -h -N -o %T 2>/dev/null) || return 1
  [ "$state" = "idle" ]
}

_slurm_cluster_log_tails() {
  local f
  for f in "$1/munge/munged.log" "$1/log/slurmctld.log" "$1/log/slurmd.log"; do
    [ -f "$f" ] || continue
    echo "--- last lines of $f" >&2
    tail -n 15 "$f" >&2
  done
}

slurm_cluster_start() {
  local dir=${1:?slurm_cluster_start: DIR missing}
  local t0=$EPOCHREALTIME node cpus ctld_port slurmd_port
  if [ "$(id -u)" -ne 0 ]; then
    echo "error: the local Slurm cluster needs root (slurmd runs the jobs as their users)" >&2
    return 1
  fi
  if [ -e "$dir" ] && [ -n "$(ls -A "$dir" 2>/dev/null)" ]; then
    echo "error: $dir is not empty: give slurm_cluster_start a new or empty directory" >&2
    return 1
  fi
  ensure_apt_packages "${AUV_SLURM_PACKAGES[@]}" || return 1
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd)
  # unix socket paths are limited to 108 bytes
  if [ ${#dir} -gt 80 ]; then
    echo "error: $dir is too long a path for munge's socket (at most 80 characters)" >&2
    return 1
  fi
  node=$(hostname -s)
  cpus=${AUV_SLURM_CPUS:-$(nproc)}
  ctld_port=$(_slurm_cluster_free_port) || return 1
  _slurm_cluster_port_taken=$ctld_port
  slurmd_port=$(_slurm_cluster_free_port) || return 1
  unset _slurm_cluster_port_taken

  # munged refuses a socket directory that others cannot traverse and a key others can read.
  chmod 0755 "$dir"
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool" "$dir/log" "$dir/pids" "$dir/run"
  chown munge:munge "$dir/munge"
  chmod 0755 "$dir/munge"
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chown munge:munge "$dir/munge/munge.key"
  chmod 0400 "$dir/munge/munge.key"

  : >"$dir/plugstack.conf"
  {
    echo "# Generated by scripts/lib/slurm-cluster.sh: a one-node test cluster, everything under $dir"
    echo "ClusterName=auvtest"
    echo "SlurmctldHost=$node(127.0.0.1)"
    echo "SlurmctldPort=$ctld_port"
    echo "SlurmdPort=$slurmd_port"
    echo "SlurmUser=root"
    echo "SlurmdUser=root"
    echo "AuthType=auth/munge"
    echo "CredType=cred/munge"
    echo "AuthInfo=socket=$dir/munge/munge.socket"
    echo "MpiDefault=none"
    echo "ProctrackType=proctrack/linuxproc"
    echo "TaskPlugin=task/none"
    echo "SelectType=select/cons_tres"
    echo "SelectTypeParameters=CR_CPU"
    echo "AccountingStorageType=accounting_storage/none"
    echo "JobAcctGatherType=jobacct_gather/none"
    echo "JobCompType=jobcomp/none"
    echo "MailProg=/bin/true"
    echo "PlugStackConfig=$dir/plugstack.conf"
    echo "ReturnToService=2"
    echo "StateSaveLocation=$dir/state"
    echo "SlurmdSpoolDir=$dir/spool"
    echo "SlurmctldPidFile=$dir/run/slurmctld.pid"
    echo "SlurmdPidFile=$dir/run/slurmd.pid"
    echo "SlurmctldLogFile=$dir/log/slurmctld.log"
    echo "SlurmdLogFile=$dir/log/slurmd.log"
    if [ -n "${AUV_SLURM_MAX_ARRAY_SIZE:-}" ]; then
      echo "MaxArraySize=$AUV_SLURM_MAX_ARRAY_SIZE"
    fi
    echo "NodeName=$node NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=1024 State=UNKNOWN"
    echo "PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP"
  } >"$dir/slurm.conf"
  echo "export SLURM_CONF=$dir/slurm.conf" >"$dir/env"
  export SLURM_CONF="$dir/slurm.conf" AUV_SLURM_CLUSTER_DIR="$dir"

  echo "==> local Slurm cluster in $dir (node $node, $cpus CPUs, ports $ctld_port/$slurmd_port)"
  if ! runuser -u munge -- munged --socket="$dir/munge/munge.socket" \
      --key-file="$dir/munge/munge.key" --pid-file="$dir/munge/munged.pid" \
      --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" ||
     ! _slurm_cluster_record_pid "$dir" munged "$dir/munge/munged.pid"; then
    echo "error: munged did not start" >&2
    _slurm_cluster_log_tails "$dir"
    slurm_cluster_stop "$dir"
    return 1
  fi
  if ! slurmctld -f "$dir/slurm.conf" ||
     ! _slurm_cluster_record_pid "$dir" slurmctld "$dir/run/slurmctld.pid" ||
     ! _slurm_cluster_wait_for 30 "slurmctld answering scontrol ping" scontrol ping; then
    echo "error: slurmctld did not start" >&2
    _slurm_cluster_log_tails "$dir"
    slurm_cluster_stop "$dir"
    return 1
  fi
  if ! slurmd -f "$dir/slurm.conf" -N "$node" ||
     ! _slurm_cluster_record_pid "$dir" slurmd "$dir/run/slurmd.pid" ||
     ! _slurm_cluster_wait_for 30 "node $node becoming idle" _slurm_cluster_node_idle "$dir"; then
    echo "error: slurmd did not start" >&2
    _slurm_cluster_log_tails "$dir"
    slurm_cluster_stop "$dir"
    return 1
  fi
  echo "==> local Slurm cluster up in $(awk -v a="$t0" -v b="$EPOCHREALTIME" 'BEGIN { printf "%.1f", b - a }') s:" \
    "munged $(<"$dir/pids/munged"), slurmctld $(<"$dir/pids/slurmctld"), slurmd $(<"$dir/pids/slurmd")"
}

# _slurm_cluster_term DIR NAME...: SIGTERM the daemons NAME, wait up to 20 s for all of
# them, SIGKILL those left; counts in the caller's stopped, adds the survivors to its left.
_slurm_cluster_term() {
  local dir=$1 name pids=() deadline alive
  shift
  for name in "$@"; do
    _slurm_cluster_alive "$dir/pids/$name" "$name" || continue
    pids+=("$name")
    stopped=$((stopped + 1))
    kill -TERM "$(<"$dir/pids/$name")" 2>/dev/null || true
  done
  [ ${#pids[@]} -gt 0 ] || return 0
  deadline=$((SECONDS + 20))
  while :; do
    alive=()
    for name in "${pids[@]}"; do
      if _slurm_cluster_alive "$dir/pids/$name" "$name"; then alive+=("$name"); fi
    done
    if [ ${#alive[@]} -eq 0 ] || [ $SECONDS -ge $deadline ]; then break; fi
    sleep 0.1
  done
  for name in ${alive[@]+"${alive[@]}"}; do
    echo "warning: $name (pid $(<"$dir/pids/$name")) ignored SIGTERM for 20 s: SIGKILL" >&2
    kill -KILL "$(<"$dir/pids/$name")" 2>/dev/null || true
  done
  [ ${#alive[@]} -eq 0 ] || sleep 0.5
  for name in ${alive[@]+"${alive[@]}"}; do
    if _slurm_cluster_alive "$dir/pids/$name" "$name"; then left+=("$name $(<"$dir/pids/$name")"); fi
  done
}

slurm_cluster_stop() {
  local dir=${1:-${AUV_SLURM_CLUSTER_DIR:-}}
  local deadline left=() jobs stopped=0
  { [ -n "$dir" ] && [ -d "$dir/pids" ]; } || return 0
  # Jobs first, so that no slurmstepd (or job) outlives slurmd.
  if _slurm_cluster_alive "$dir/pids/slurmctld" slurmctld; then
    jobs=$(SLURM_CONF="$dir/slurm.conf" squeue -h -o %A 2>/dev/null || true)
    if [ -n "$jobs" ]; then
      # shellcheck disable=SC2086 # one word per job id
      SLURM_CONF="$dir/slurm.conf" scancel $jobs 2>/dev/null || true
      deadline=$((SECONDS + 15))
      while [ $SECONDS -lt $deadline ] &&
            [ -n "$(SLURM_CONF="$dir/slurm.conf" squeue -h -o %A 2>/dev/null || true)" ]; do
        sleep 0.2
      done
    fi
  fi
  # slurmd and slurmctld together (each takes about 2 s to exit), munged after them
  _slurm_cluster_term "$dir" slurmd slurmctld
  _slurm_cluster_term "$dir" munged
  if [ ${#left[@]} -gt 0 ]; then
    echo "error: still running: ${left[*]}" >&2
    return 1
  fi
  if [ $stopped -gt 0 ]; then echo "==> local Slurm cluster in $dir stopped"; fi
}

slurm_cluster_status() {
  local dir=${1:-${AUV_SLURM_CLUSTER_DIR:-}} name running=0
  if [ -z "$dir" ] || [ ! -f "$dir/slurm.conf" ]; then
    echo "no local Slurm cluster in ${dir:-(no directory given)}"
    return 1
  fi
  for name in munged slurmctld slurmd; do
    if _slurm_cluster_alive "$dir/pids/$name" "$name"; then
      echo "$name: running, pid $(<"$dir/pids/$name")"
      running=$((running + 1))
    else
      echo "$name: not running"
    fi
  done
  echo "SLURM_CONF=$dir/slurm.conf"
  if [ $running -eq 3 ]; then
    SLURM_CONF="$dir/slurm.conf" sinfo
    SLURM_CONF="$dir/slurm.conf" squeue
  fi
  [ $running -eq 3 ]
}
