#!/usr/bin/env bash
# A one-node Slurm cluster on loopback (Debian's slurm-wlm and munge, daemons in the
# foreground under this script), a 4-run sweep submitted with catsim-sweep --slurm, and the
# same sweep run locally: collect gives the same results.csv (but for wall times).
#   tests/tools/slurm_sweep.sh BIN_DIR SOURCE_DIR
set -euo pipefail
bin=$1 src=$2
for p in munged mungekey slurmctld slurmd sbatch; do
  command -v "$p" >/dev/null || { echo "slurm_sweep: $p is missing (apt-get install slurm-wlm munge)"; exit 1; }
done
w=$(mktemp -d /tmp/catsim_slurm.XXXXXX)
chmod 755 "$w"
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  sleep 0.5
  for p in "${pids[@]}"; do kill -9 "$p" 2>/dev/null || true; done
  pkill -9 -f "slurmstepd.*$w" 2>/dev/null || true
  [ -n "${KEEP:-}" ] || rm -rf "$w"
}
trap cleanup EXIT

# munge: a private key and socket
mkdir -p "$w/munge" && chmod 755 "$w/munge"
mungekey --create --keyfile "$w/munge/key" >/dev/null 2>&1 || dd if=/dev/urandom of="$w/munge/key" bs=1024 count=1 2>/dev/null
chmod 600 "$w/munge/key"
munged --foreground --force --key-file "$w/munge/key" --socket "$w/munge/sock" --pid-file "$w/munge/pid" \
  --seed-file "$w/munge/seed" </dev/null >"$w/munged.log" 2>&1 &
pids+=($!)

# free ports
port() { /usr/bin/python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1])'; }
cport=$(port) dport=$(port)
host=$(hostname -s)
node=$(slurmd -C | head -1)
mkdir -p "$w/state" "$w/spool" "$w/log"
cat >"$w/slurm.conf" <<CONF
ClusterName=catsimtest
SlurmctldHost=$host
SlurmctldPort=$cport
SlurmdPort=$dport
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$w/munge/sock
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$w/state
SlurmdSpoolDir=$w/spool
SlurmctldPidFile=$w/slurmctld.pid
SlurmdPidFile=$w/slurmd.pid
SlurmctldLogFile=$w/log/slurmctld.log
SlurmdLogFile=$w/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerParameters=batch_sched_delay=0
MpiDefault=none
ReturnToService=2
$node
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$w/slurm.conf
for i in $(seq 50); do [ -S "$w/munge/sock" ] && break; sleep 0.1; done
(cd "$w" && exec slurmctld -D -i -f "$SLURM_CONF" </dev/null >"$w/log/ctld.out" 2>&1) &
pids+=($!)
(cd "$w" && exec slurmd -D -f "$SLURM_CONF" -N "$host" </dev/null >"$w/log/d.out" 2>&1) &
pids+=($!)
for i in $(seq 100); do
  sinfo -h -o %t 2>/dev/null | grep -q idle && break
  sleep 0.2
done
sinfo -h -o %t | grep -q idle || { echo "slurm_sweep: the node never came up"; cat "$w"/log/*; exit 1; }

# the same sweep, on the cluster (2 runs per array task) and locally
sc=$w/s.yaml
cat >"$sc" <<'YAML'
args:
  speed: 2.0
  out: {default: $(cwd)}
step: 0.01
duration: 0.5
vehicles:
  - {robot: car}
plugins:
  - {plugin: physics_bullet, params: {world: empty}}
  - {plugin: stepvel, robot: car, params: {constVel: $(arg speed)}}
metrics: {file: $(arg out)/summary.json}
YAML
"$bin/catsim-sweep" "$sc" --grid 'speed=[1.0,3.0]' --seeds 1..2 --slurm --chunk 2 --time 5 --wait --out "$w/slurm_out" \
  >"$w/slurm_table.txt" 2>"$w/slurm_err.txt" || { cat "$w/slurm_err.txt" "$w"/slurm_out/slurm/*.out 2>/dev/null; exit 1; }
"$bin/catsim-sweep" "$sc" --grid 'speed=[1.0,3.0]' --seeds 1..2 --jobs 2 --out "$w/local_out" >/dev/null 2>&1
cat "$w/slurm_table.txt"
# the same rows once the columns of wall time are left out
strip() {
  /usr/bin/python3 - "$1" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
drop = {"run_wall_s", "wall_time_s", "real_time_factor"}
for r in rows:
    print(",".join(f"{k}={v}" for k, v in r.items() if k not in drop))
PY
}
if ! diff <(strip "$w/slurm_out/results.csv") <(strip "$w/local_out/results.csv"); then
  echo "slurm_sweep: results.csv differs between the Slurm and the local sweep"
  exit 1
fi
n=$(tail -n +2 "$w/slurm_out/results.csv" | grep -c ',ok,')
[ "$n" = 4 ] || { echo "slurm_sweep: $n of 4 runs ok"; exit 1; }
ls "$w/slurm_out/slurm/" | grep -q '_1.out' || { echo "slurm_sweep: no second array task"; exit 1; }
echo "slurm_sweep: 4 runs in 2 array tasks; results.csv equals the local sweep's"
