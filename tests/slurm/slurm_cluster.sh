#!/usr/bin/env bash
# A one-node Slurm cluster on this machine, in a folder of its own: munged, slurmctld and slurmd
# with a configuration written there (the machine as the node, its CPUs, no accounting), on
# their own ports and sockets, so nothing of a system Slurm or munge is used or touched.
#   source tests/slurm/slurm_cluster.sh; cluster_start DIR; ...; cluster_stop
# cluster_start exports SLURM_CONF; cluster_stop stops every daemon it started (call it from an
# EXIT trap: it is safe to call twice, or after a failed start).

cluster_log() { echo "slurm-cluster: $*" >&2; }

cluster_stop() {
  local dir=${CLUSTER_DIR:-}
  [ -n "$dir" ] || return 0
  for daemon in slurmd slurmctld munged; do
    local pidfile=$dir/run/$daemon.pid
    [ -s "$pidfile" ] || continue
    local pid
    pid=$(cat "$pidfile")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
    kill -9 "$pid" 2>/dev/null || true
    rm -f "$pidfile"
  done
  CLUSTER_DIR=
}

# Prints the daemons' logs (for a failed test).
cluster_logs() {
  for f in "$CLUSTER_DIR"/log/*.log; do
    [ -f "$f" ] && { echo "---- $f"; tail -n 30 "$f"; }
  done
}

cluster_start() {
  CLUSTER_DIR=$(realpath -m "$1")  # slurm.conf's paths must be absolute
  local dir=$CLUSTER_DIR
  mkdir -p "$dir"/{run,log,state,spool,munge}
  chmod 700 "$dir/munge"
  # munge: a key of our own, its socket in the folder
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge/munge.key"
  local socket=$dir/munge/munge.socket
  munged --force --key-file="$dir/munge/munge.key" --socket="$socket" --pid-file="$dir/run/munged.pid" \
    --log-file="$dir/log/munged.log" --seed-file="$dir/munge/munged.seed" || { cluster_log "munged did not start"; return 1; }
  # the node as slurmd sees this machine (CPUs, sockets, cores, memory less a margin)
  local node
  node=$(slurmd -C | head -n 1 | sed -E 's/^NodeName=[^ ]+ //; s/RealMemory=([0-9]+)/RealMemory=\1/')
  local memory
  memory=$(echo "$node" | sed -nE 's/.*RealMemory=([0-9]+).*/\1/p')
  node=$(echo "$node" | sed -E "s/RealMemory=[0-9]+/RealMemory=$((memory * 9 / 10))/")
  local host
  host=$(hostname -s)
  local port=${SLURM_TEST_PORT:-16817}
  cat >"$dir/slurm.conf" <<CONF
# written by tests/slurm/slurm_cluster.sh: one node, this machine, nothing shared with a system Slurm
ClusterName=psoplan-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool/slurmd-%n
SlurmctldPidFile=$dir/run/slurmctld.pid
SlurmdPidFile=$dir/run/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
MinJobAge=300
NodeName=psoplan-node NodeHostname=$host NodeAddr=127.0.0.1 $node State=UNKNOWN
PartitionName=test Nodes=psoplan-node Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -f "$SLURM_CONF" -i || { cluster_log "slurmctld did not start"; cluster_logs; return 1; }
  slurmd -f "$SLURM_CONF" -N psoplan-node || { cluster_log "slurmd did not start"; cluster_logs; return 1; }
  # up when sinfo shows the node idle
  for _ in $(seq 120); do
    [ "$(sinfo -h -n psoplan-node -o %T 2>/dev/null)" = idle ] && { cluster_log "node psoplan-node idle ($(sinfo -h -o '%c CPUs'))"; return 0; }
    sleep 0.5
  done
  cluster_log "the node did not become idle in 60 s: $(sinfo 2>&1 | tail -n 2)"
  cluster_logs
  return 1
}
