#!/usr/bin/env bash
# Bring up a single-node SLURM on this machine from Debian's packages (slurm-wlm, munge), for the
# cluster tests (tests/cluster/test_slurm.py) and for trying the slurm profile by hand:
#
#     tests/cluster/start_slurm.sh [STATE_DIR]     # prints the partition name on success
#     tests/cluster/stop_slurm.sh  [STATE_DIR]     # stops every daemon this script started
#
# STATE_DIR (default /var/tmp/woundheal-slurm) holds the munge key, socket and logs, SLURM's state,
# spool, logs and pid files, and `pids` (one "name pid" a line: what stop_slurm.sh kills, by PID).
# The only file written outside it is /etc/slurm/slurm.conf, which must be there: the
# executor plugin's job step clears SLURM_CONF before its nested srun (workflow-notes.md). An
# existing slurm.conf that this script did not write is never touched: it stops instead.
#
# Exit status 0: the node is idle and `srun true` works. Otherwise the last line on stderr,
# "start_slurm: cannot start: <reason>", says why, and the daemons started so far are stopped.
# Needs root (daemons, /etc/slurm). Installs slurm-wlm and munge with apt-get if they are missing
# and WOUNDHEAL_SLURM_INSTALL is not 0.
set -uo pipefail

STATE=${1:-${WOUNDHEAL_SLURM_STATE:-/var/tmp/woundheal-slurm}}
CONF=/etc/slurm/slurm.conf
MARKER="# written by woundheal tests/cluster/start_slurm.sh"
HERE=$(cd "$(dirname "$0")" && pwd)
WAIT=${WOUNDHEAL_SLURM_WAIT:-60}   # seconds to wait for each daemon and for the node to be idle

fail() {
  echo "start_slurm: cannot start: $*" >&2
  if [ -s "$STATE/pids" ]; then "$HERE/stop_slurm.sh" "$STATE" >&2 || true; fi
  exit 1
}

[ "$(id -u)" = 0 ] || fail "needs root (daemons and $CONF); running as uid $(id -u)"

# ---------------------------------------------------------------- packages
need=()
for b in munged slurmctld slurmd sinfo srun sbatch squeue scancel; do
  command -v "$b" >/dev/null 2>&1 || need+=("$b")
done
if [ ${#need[@]} -gt 0 ]; then
  if [ "${WOUNDHEAL_SLURM_INSTALL:-1}" = 0 ]; then
    fail "missing ${need[*]} (apt-get install slurm-wlm munge; WOUNDHEAL_SLURM_INSTALL=0 forbids it)"
  fi
  command -v apt-get >/dev/null 2>&1 || fail "missing ${need[*]} and no apt-get to install slurm-wlm munge"
  echo "start_slurm: installing slurm-wlm munge" >&2
  (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq slurm-wlm munge) \
    >"/tmp/woundheal-slurm-apt.$$.log" 2>&1 \
    || fail "apt-get install slurm-wlm munge failed: $(tail -n 2 /tmp/woundheal-slurm-apt.$$.log | tr '\n' ' ')"
  for b in munged slurmctld slurmd sinfo srun; do
    command -v "$b" >/dev/null 2>&1 || fail "$b still missing after installing slurm-wlm munge"
  done
fi
id munge >/dev/null 2>&1 || fail "no 'munge' user (the munge package creates it)"

# ---------------------------------------------------------------- one SLURM at a time
if [ -e "$CONF" ] && ! grep -qF "$MARKER" "$CONF"; then
  fail "$CONF exists and was not written by this script (a real SLURM configuration?): not touching it"
fi
if [ -e "$CONF" ]; then
  owner=$(sed -n 's/^# state: //p' "$CONF")
  if [ -n "$owner" ] && [ "$owner" != "$STATE" ] && [ -s "$owner/pids" ]; then
    alive=0
    while read -r _ pid; do kill -0 "$pid" 2>/dev/null && alive=1; done <"$owner/pids"
    [ $alive = 1 ] && fail "another test SLURM is running (state $owner); stop it with tests/cluster/stop_slurm.sh $owner"
  fi
fi
if [ -s "$STATE/pids" ]; then "$HERE/stop_slurm.sh" "$STATE" >&2 || true; fi   # stale run of ours
for port in 6817 6818; do
  if (exec 3<>"/dev/tcp/127.0.0.1/$port") 2>/dev/null; then
    fail "port $port is in use (another slurmctld/slurmd?)"
  fi
done

# ---------------------------------------------------------------- state folder
mkdir -p "$STATE" || fail "cannot create $STATE"
chmod 755 "$STATE"
rm -rf "$STATE/munge" "$STATE/slurmctld" "$STATE/slurmd"
mkdir -p "$STATE/munge" "$STATE/slurmctld" "$STATE/slurmd" "$STATE/log"
: >"$STATE/pids"
# munged refuses keys, sockets and logs that others could write, and a socket folder others
# cannot enter: its folder is munge's, 0755, the key 0400
chown munge:munge "$STATE/munge"
chmod 755 "$STATE/munge"
# a fresh key per cluster (1024 random bytes, as mungekey makes)
dd if=/dev/urandom of="$STATE/munge/munge.key" bs=1024 count=1 status=none || fail "cannot write the munge key"
chown munge:munge "$STATE/munge/munge.key"
chmod 400 "$STATE/munge/munge.key"
SOCK="$STATE/munge/munge.socket"

start() {  # start NAME CMD...: run a daemon in the foreground in the background, record its PID
  local name=$1; shift
  setsid "$@" >"$STATE/log/$name.out" 2>&1 </dev/null &
  echo "$name $!" >>"$STATE/pids"
}

wait_for() {  # wait_for NAME CMD...: poll CMD until it succeeds, at most $WAIT seconds, while
  local name=$1; shift   # the daemon NAME (its last recorded PID) is alive
  local t0=$SECONDS pid
  pid=$(awk -v n="$name" '$1 == n {p = $2} END {print p}' "$STATE/pids")
  until "$@" >/dev/null 2>&1; do
    [ $((SECONDS - t0)) -ge "$WAIT" ] && return 1
    if [ -n "$pid" ] && ! kill -0 "$pid" 2>/dev/null; then
      echo "start_slurm: $name ($pid) exited" >&2
      return 1
    fi
    sleep 0.5
  done
}

# ---------------------------------------------------------------- munged
# setpriv execs (no fork), so the recorded PID is munged's own
start munged setpriv --reuid=munge --regid=munge --init-groups munged -F --key-file="$STATE/munge/munge.key" --socket="$SOCK" \
  --pid-file="$STATE/munge/munged.pid" --log-file="$STATE/munge/munged.log" \
  --seed-file="$STATE/munge/munged.seed"
wait_for munged bash -c "munge -S '$SOCK' -n | unmunge -S '$SOCK'" \
  || fail "munged did not answer on $SOCK within ${WAIT}s: $(tail -n 3 "$STATE/munge/munged.log" "$STATE/log/munged.out" 2>/dev/null | tr '\n' ' ')"

# ---------------------------------------------------------------- slurm.conf
HOST=$(hostname -s)
CPUS=${WOUNDHEAL_SLURM_CPUS:-2}
[ "$(nproc)" -lt "$CPUS" ] && CPUS=$(nproc)
MEM_MB=$(awk '/MemTotal/ {print int($2 / 1024 * 0.8)}' /proc/meminfo)
PARTITION=${WOUNDHEAL_SLURM_PARTITION:-debug}
mkdir -p /etc/slurm || fail "cannot create /etc/slurm"
cat >"$CONF" <<EOF
$MARKER
# state: $STATE
# A single-node test cluster on $HOST; removed by tests/cluster/stop_slurm.sh.
ClusterName=woundheal
SlurmctldHost=$HOST(127.0.0.1)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$SOCK
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
ReturnToService=2
# finished jobs stay visible to squeue for 10 min: the executor plugin reads job states with
# squeue when there is no accounting database (sacct needs one)
MinJobAge=600
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
StateSaveLocation=$STATE/slurmctld
SlurmdSpoolDir=$STATE/slurmd
SlurmctldPidFile=$STATE/slurmctld/slurmctld.pid
SlurmdPidFile=$STATE/slurmd/slurmd.pid
SlurmctldLogFile=$STATE/log/slurmctld.log
SlurmdLogFile=$STATE/log/slurmd.log
SlurmctldDebug=info
SlurmdDebug=info
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
NodeName=$HOST NodeAddr=127.0.0.1 CPUs=$CPUS RealMemory=$MEM_MB State=UNKNOWN
PartitionName=$PARTITION Nodes=$HOST Default=YES MaxTime=INFINITE State=UP OverSubscribe=NO
EOF

# ---------------------------------------------------------------- slurmctld, slurmd
start slurmctld slurmctld -D -i -f "$CONF"
wait_for slurmctld scontrol ping \
  || fail "slurmctld did not answer within ${WAIT}s: $(tail -n 3 "$STATE/log/slurmctld.log" "$STATE/log/slurmctld.out" 2>/dev/null | tr '\n' ' ')"
start slurmd slurmd -D -f "$CONF" -N "$HOST"
idle() { sinfo -h -N -n "$HOST" -o '%t' | grep -qx idle; }
wait_for slurmd idle \
  || fail "node $HOST not idle within ${WAIT}s (sinfo: $(sinfo -h -N -o '%N %t %E' 2>&1 | tr '\n' ' ')); slurmd log: $(tail -n 3 "$STATE/log/slurmd.log" "$STATE/log/slurmd.out" 2>/dev/null | tr '\n' ' ')"
out=$(timeout 60 srun -N1 -n1 -t 1 true 2>&1) || fail "srun true failed: $out"
echo "start_slurm: node $HOST idle ($CPUS CPUs, ${MEM_MB} MB) in partition $PARTITION; state $STATE" >&2
echo "$PARTITION"
