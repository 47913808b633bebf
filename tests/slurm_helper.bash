# A one-node Slurm on this machine for the tests: munged, slurmctld and slurmd started on
# localhost from a generated slurm.conf, everything (keys, sockets, state, logs) in one folder.
#
#   slurm_up DIR     start it (skips the test file when Slurm, munge or root are missing);
#                    exports SLURM_CONF
#   slurm_down DIR   stop it

free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }

slurm_up() {
  local d=$1 host cpus mem
  for p in munged slurmctld slurmd sbatch squeue; do command -v "$p" >/dev/null || skip "no $p (make deps installs slurm-wlm and munge)"; done
  [ "$(id -u)" -eq 0 ] || skip "slurmd runs as root"
  host=$(hostname -s)
  cpus=$(nproc)
  mem=$(awk '/MemTotal/ { print int($2 / 1024 / 2) }' /proc/meminfo)
  mkdir -p "$d/state" "$d/spool"
  head -c 1024 /dev/urandom > "$d/munge.key"
  chmod 400 "$d/munge.key"
  munged --socket="$d/munge.socket" --key-file="$d/munge.key" --pid-file="$d/munged.pid" \
    --log-file="$d/munged.log" --seed-file="$d/munge.seed" --force
  cat > "$d/slurm.conf" <<EOF
ClusterName=glossatest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$d/munge.socket
CredType=cred/munge
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldPort=$(free_port)
SlurmdPort=$(free_port)
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SlurmctldLogFile=$d/slurmctld.log
SlurmdLogFile=$d/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$d/slurm.conf
  slurmctld -f "$SLURM_CONF"
  slurmd -f "$SLURM_CONF"
  for _ in $(seq 100); do
    sinfo -h -o %T 2>/dev/null | grep -q idle && return 0
    sleep 0.2
  done
  echo "Slurm did not come up: $(tail -3 "$d/slurmctld.log" "$d/slurmd.log")" >&2
  return 1
}

slurm_down() {
  local d=$1 f pid
  for f in slurmd slurmctld munged; do
    [ -s "$d/$f.pid" ] || continue
    pid=$(cat "$d/$f.pid")
    kill "$pid" 2>/dev/null || true
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
  done
}
# SPDX-License-Identifier: GPL-3.0-or-later
