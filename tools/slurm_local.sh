#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, for trying and testing `groundfusion sweep --slurm`.
#   tools/slurm_local.sh start DIR   munged + slurmctld + slurmd with their key, configuration,
#                                    state, spool, logs and pid files all under DIR; waits until
#                                    the node is idle; prints `export SLURM_CONF=DIR/slurm.conf`
#   tools/slurm_local.sh stop DIR    stops the three daemons by the PIDs in DIR's pid files
# Needs root and Debian's slurm-wlm and munge (tools/setup.sh installs them); installs nothing.
# It shares nothing with a system Slurm or munge: its own socket, key and ports.
set -euo pipefail

usage() { sed -n '2,8p' "$0" >&2; exit 2; }
[ $# -eq 2 ] || usage
cmd="$1"
dir="$2"

stop() {
  local name pid
  for name in slurmd slurmctld munged; do
    [ -f "$dir/$name.pid" ] || continue
    pid="$(cat "$dir/$name.pid")"
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$dir/$name.pid"
  done
}

start() {
  for b in munged mungekey slurmctld slurmd sinfo; do
    command -v "$b" >/dev/null || { echo "slurm_local.sh: $b not found (run tools/setup.sh)" >&2; exit 2; }
  done
  [ "$(id -u)" = 0 ] || { echo "slurm_local.sh: the daemons run as root here; run as root" >&2; exit 2; }
  mkdir -p "$dir/state" "$dir/spool" "$dir/munge"
  dir="$(cd "$dir" && pwd)"
  chmod 700 "$dir/munge"
  mungekey --create --keyfile="$dir/munge/munge.key" --force
  # --force: the socket's folder lies under a world-writable /tmp, which munged otherwise refuses.
  munged --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munged.pid" --log-file="$dir/munged.log" --seed-file="$dir/munge/munged.seed"
  local host port
  host="$(hostname -s)"
  # Ports chosen from the folder so two clusters (two CI checkouts) do not collide.
  port=$(( 20000 + $(printf '%s' "$dir" | cksum | cut -d' ' -f1) % 20000 ))
  cat > "$dir/slurm.conf" <<EOF
# One-node test cluster written by tools/slurm_local.sh.
ClusterName=gftest
SlurmctldHost=$host
SlurmctldPort=$port
SlurmdPort=$(( port + 1 ))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/filetxt
JobCompLoc=$dir/jobcomp.txt
MinJobAge=3600
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -i
  slurmd
  for _ in $(seq 100); do
    if sinfo -h -o '%T' 2>/dev/null | grep -qx idle; then
      echo "export SLURM_CONF=$dir/slurm.conf"
      return 0
    fi
    sleep 0.3
  done
  echo "slurm_local.sh: the node did not become idle within 30 s; logs in $dir" >&2
  sinfo >&2 || true
  stop
  exit 1
}

case "$cmd" in
  start) start ;;
  stop) stop ;;
  *) usage ;;
esac
