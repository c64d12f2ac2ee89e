#!/usr/bin/env bash
# A one-node Slurm cluster on loopback for the test suite, started by hand (no systemd):
#
#   tools/local-slurm.sh start STATE_FILE   install what is missing (Debian 12: slurmctld, slurmd,
#                                           slurm-client, munge), write a munge key and slurm.conf
#                                           in a new folder under /tmp, start munged, slurmctld and
#                                           slurmd, wait until the node is idle, write STATE_FILE
#   tools/local-slurm.sh stop STATE_FILE    end the daemons that start started, by their PIDs, and
#                                           remove its folder
#   tools/local-slurm.sh install            only install what is missing (tools/setup.sh calls it,
#                                           so the tests themselves need no network)
#
# STATE_FILE is shell: `. STATE_FILE` sets SLURM_CONF (what sbatch, squeue and scontrol read) and
# VKPHONG_SLURM_DIR. Nothing outside that folder is configured: the system's /etc/slurm and
# /etc/munge are neither read by the daemons nor written. Installing needs root. Where the cluster
# cannot start, one line on stderr says why (then the daemons' logs) and the exit code is 1.
set -euo pipefail

die() {
  echo "local-slurm: $*" >&2
  exit 1
}

[[ ($# -eq 2 && ($1 == start || $1 == stop)) || ($# -eq 1 && $1 == install) ]] ||
  die "usage: $0 start|stop STATE_FILE, or $0 install"
action=$1
state_file=${2:-}

# A free TCP port on 127.0.0.1: nothing answers a connection to it. Chosen below the kernel's
# ephemeral range, so that no outgoing connection (the daemons' own among them) can take it as its
# source port between the choice and the daemon's bind.
free_port() {
  local port ephemeral_start
  read -r ephemeral_start _ </proc/sys/net/ipv4/ip_local_port_range
  ((ephemeral_start > 12000)) || die "no port range below the ephemeral ports ($ephemeral_start)"
  for _ in $(seq 1 200); do
    port=$((10000 + RANDOM % (ephemeral_start - 10000)))
    if ! (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
      echo "$port"
      return
    fi
  done
  die "no free TCP port found on 127.0.0.1"
}

install_missing() {
  local missing=()
  command -v munged >/dev/null || missing+=(munge)
  command -v slurmctld >/dev/null || missing+=(slurmctld)
  command -v slurmd >/dev/null || missing+=(slurmd)
  command -v sbatch >/dev/null || missing+=(slurm-client)
  ((${#missing[@]} == 0)) && return
  [[ $(id -u) == 0 ]] || die "cannot start Slurm: ${missing[*]} not installed and not root to install them"
  echo "local-slurm: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  # The packages' own services must not start: the only daemons are the ones started below. Where
  # no policy-rc.d exists, one that refuses every start is there for the install only.
  local policy=/usr/sbin/policy-rc.d made_policy=0
  if [[ ! -e $policy ]]; then
    printf '#!/bin/sh\nexit 101\n' >"$policy" && chmod 755 "$policy" && made_policy=1
  fi
  local installed=1
  if ! apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null; then
    apt-get update -q >/dev/null && apt-get install -y -q --no-install-recommends "${missing[@]}" >/dev/null ||
      installed=0
  fi
  ((made_policy)) && rm -f "$policy"
  ((installed)) || die "cannot start Slurm: apt-get could not install ${missing[*]}"
}

# Starts a daemon in the foreground of its own session, output to its log, and records its PID.
start_daemon() {
  local name=$1
  shift
  setsid "$@" </dev/null >>"$dir/log/$name.out" 2>&1 &
  local pid=$!
  echo $pid >"$dir/pids/$name"
  # setsid runs the daemon in its own process (it execs, as this shell's job leads no group).
  for _ in $(seq 1 50); do
    [[ -r /proc/$pid/comm && $(</proc/"$pid"/comm) != setsid ]] && return
    sleep 0.1
  done
}

show_logs() {
  local log
  for log in "$dir"/log/*; do
    [[ -s $log ]] && { echo "--- $log" >&2; tail -n 15 "$log" >&2; }
  done
  return 0
}

# The PID in $dir/pids/NAME when that process is still the daemon we started.
running_pid() {
  local file="$dir/pids/$1" pid
  [[ -f $file ]] || return 1
  pid=$(<"$file")
  [[ -r /proc/$pid/comm && $(</proc/"$pid"/comm) == "$1" ]] || return 1
  echo "$pid"
}

stop_cluster() {
  local name pid
  for name in slurmd slurmctld munged; do
    pid=$(running_pid "$name") || continue
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 1 100); do
      running_pid "$name" >/dev/null || break
      sleep 0.1
    done
    if running_pid "$name" >/dev/null; then
      kill -KILL "$pid" 2>/dev/null || true
    fi
  done
}

if [[ $action == install ]]; then
  install_missing
  exit 0
fi

if [[ $action == stop ]]; then
  [[ -f $state_file ]] || exit 0
  dir=$(sed -n 's/^VKPHONG_SLURM_DIR=//p' "$state_file")
  [[ $dir == /tmp/vkphong-slurm.* && -d $dir/pids ]] || die "$state_file names no cluster folder"
  stop_cluster
  rm -rf "$dir"
  rm -f "$state_file"
  exit 0
fi

# start: a cluster this state file names already is stopped first.
if [[ -f $state_file ]]; then
  "$0" stop "$state_file"
fi
install_missing
dir=$(mktemp -d /tmp/vkphong-slurm.XXXXXX)
chmod 700 "$dir"
mkdir -p "$dir"/{etc,log,pids,munge,state,spool}
chmod 700 "$dir"/munge
trap 'status=$?; if ((status != 0)); then show_logs; stop_cluster; rm -rf "$dir"; fi' EXIT

head -c 1024 /dev/urandom >"$dir/etc/munge.key"
chmod 400 "$dir/etc/munge.key"
socket="$dir/munge/munge.socket.2"
start_daemon munged munged --foreground --force --key-file="$dir/etc/munge.key" --socket="$socket" \
  --pid-file="$dir/munge/munged.pid" --seed-file="$dir/munge/munged.seed" --log-file="$dir/log/munged.log"
for _ in $(seq 1 100); do
  [[ -S $socket ]] && break
  running_pid munged >/dev/null || die "cannot start Slurm: munged exited (log: $dir/log/munged.log)"
  sleep 0.1
done
[[ -S $socket ]] || die "cannot start Slurm: munged made no socket"

cpus=$(nproc)
ctld_port=$(free_port)
slurmd_port=$(free_port)
[[ $ctld_port != "$slurmd_port" ]] || slurmd_port=$(free_port)
conf="$dir/etc/slurm.conf"
: >"$dir/etc/plugstack.conf"
cat >"$conf" <<EOF
ClusterName=vkphong
SlurmctldHost=localhost
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$socket
CredType=cred/munge
PlugStackConfig=$dir/etc/plugstack.conf
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/state/slurmctld.pid
SlurmdPidFile=$dir/spool/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/log/jobcomp.txt
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
MpiDefault=none
ReturnToService=2
JobRequeue=1
MinJobAge=600
KillWait=10
InactiveLimit=0
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=512 State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF=$conf
start_daemon slurmctld slurmctld -D -f "$conf"
start_daemon slurmd slurmd -D -f "$conf" -N localhost

state=""
for _ in $(seq 1 300); do
  running_pid slurmctld >/dev/null || die "cannot start Slurm: slurmctld exited"
  running_pid slurmd >/dev/null || die "cannot start Slurm: slurmd exited"
  state=$(sinfo -h -n localhost -o %T 2>/dev/null || true)
  [[ $state == idle ]] && break
  sleep 0.2
done
[[ $state == idle ]] || die "cannot start Slurm: the node is '${state:-not known}' after 60 s, not idle"

mkdir -p "$(dirname "$state_file")"
printf 'VKPHONG_SLURM_DIR=%s\nSLURM_CONF=%s\nexport SLURM_CONF\n' "$dir" "$conf" >"$state_file"
trap - EXIT
echo "local-slurm: node localhost idle ($cpus CPUs), slurmctld on 127.0.0.1:$ctld_port, state in $state_file"
