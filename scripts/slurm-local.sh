#!/usr/bin/env bash
# A single-node Slurm cluster on this machine, for tests and trying `ikbench sweep --slurm`:
# Debian's munge, slurmctld and slurmd (scripts/install-deps.sh, group IKB_WITH_SLURM), a generated
# slurm.conf with this machine's hostname and cores, no cgroups, no accounting; everything (conf,
# state, spool, logs, the munge key and socket) in one folder.
#   bash scripts/slurm-local.sh start DIR   # DIR must not exist; prints `export SLURM_CONF=DIR/slurm.conf`
#   bash scripts/slurm-local.sh stop DIR    # stops the daemons it started there (pid files), removes DIR
# Needs root (SlurmUser=root; munged runs as the munge user). Use the printed SLURM_CONF for
# sbatch, squeue and sacct. Ports: two free ones, or IKB_SLURMCTLD_PORT and IKB_SLURMD_PORT.
set -euo pipefail

usage() { echo "usage: $0 start|stop DIR" >&2; exit 2; }
(($# == 2)) || usage
cmd=$1 dir=$2

stop() {
  [[ -d "$dir" ]] || return 0
  for d in slurmd slurmctld munged; do
    f="$dir/$d.pid"
    [[ -s "$f" ]] || continue
    pid=$(cat "$f")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
  done
  rm -rf "$dir"
}

start() {
  [[ ! -e "$dir" ]] || { echo "slurm-local: $dir exists; stop it first or choose another folder" >&2; exit 2; }
  for b in munged mungekey slurmctld slurmd sbatch; do
    command -v "$b" >/dev/null || [[ -x /usr/sbin/$b ]] ||
      { echo "slurm-local: $b not found: IKB_WITH_SLURM=1 bash scripts/install-deps.sh" >&2; exit 77; }
  done
  [[ $(id -u) -eq 0 ]] || { echo "slurm-local: needs root (SlurmUser=root)" >&2; exit 77; }
  mkdir -p "$dir"
  dir=$(cd "$dir" && pwd)
  chmod 755 "$dir"
  mkdir -p "$dir/munge" "$dir/state" "$dir/spool"
  chown munge:munge "$dir/munge"
  chmod 700 "$dir/munge"
  runuser -u munge -- test -w "$dir/munge" ||
    { echo "slurm-local: the munge user cannot reach $dir/munge: make the folders above it traversable (chmod 755)" >&2; exit 1; }
  runuser -u munge -- /usr/sbin/mungekey --create --keyfile="$dir/munge/munge.key"
  runuser -u munge -- /usr/sbin/munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/socket" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/seed"
  for _ in $(seq 50); do [[ -s "$dir/munge/munged.pid" ]] && break; sleep 0.1; done
  cp "$dir/munge/munged.pid" "$dir/munged.pid"
  host=$(hostname -s)
  # Two free TCP ports unless given (a second cluster on this machine, e.g. another checkout's
  # test run, must not meet the first one's daemons on Slurm's default 6817/6818).
  local ports
  ports=$(python3 -c 'import socket
s = [socket.socket() for _ in range(2)]
for x in s: x.bind(("", 0))
print(*(x.getsockname()[1] for x in s))')
  read -r ctld_port slurmd_port <<<"$ports"
  ctld_port=${IKB_SLURMCTLD_PORT:-$ctld_port} slurmd_port=${IKB_SLURMD_PORT:-$slurmd_port}
  cat > "$dir/slurm.conf" <<CONF
ClusterName=ikblocal
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
MinJobAge=300
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=local Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  /usr/sbin/slurmctld -f "$SLURM_CONF"
  /usr/sbin/slurmd -f "$SLURM_CONF"
  for _ in $(seq 100); do
    if sinfo -h -o %T 2>/dev/null | grep -qE '^(idle|mixed|allocated)'; then
      echo "export SLURM_CONF=$SLURM_CONF"
      return 0
    fi
    sleep 0.2
  done
  echo "slurm-local: the node did not come up in 20 s; logs in $dir" >&2
  tail -5 "$dir/slurmctld.log" "$dir/slurmd.log" >&2 || true
  exit 1
}

case "$cmd" in
  start) start ;;
  stop) stop ;;
  *) usage ;;
esac
