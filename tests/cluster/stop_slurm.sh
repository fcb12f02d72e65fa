#!/usr/bin/env bash
# Stop the single-node SLURM that tests/cluster/start_slurm.sh started with the same STATE_DIR:
# cancel its jobs, stop slurmd, slurmctld and munged by the PIDs it recorded (SIGTERM, then
# SIGKILL after 10 s), and remove the /etc/slurm/slurm.conf it wrote. Kills nothing else.
#
#     tests/cluster/stop_slurm.sh [STATE_DIR]      # default /var/tmp/woundheal-slurm
set -uo pipefail

STATE=${1:-${WOUNDHEAL_SLURM_STATE:-/var/tmp/woundheal-slurm}}
CONF=/etc/slurm/slurm.conf
MARKER="# written by woundheal tests/cluster/start_slurm.sh"
PIDS="$STATE/pids"

ours_conf() { [ -e "$CONF" ] && grep -qF "$MARKER" "$CONF" && grep -qxF "# state: $STATE" "$CONF"; }

if [ ! -s "$PIDS" ]; then
  echo "stop_slurm: nothing recorded in $PIDS" >&2
  ours_conf && rm -f "$CONF"
  exit 0
fi

# the jobs of this test cluster (all of them are ours), so slurmd does not leave job steps behind
if ours_conf && command -v scancel >/dev/null 2>&1; then
  timeout 10 scancel --full --quiet --user="$(id -un)" 2>/dev/null || true
fi

# daemons in reverse start order: slurmd, slurmctld, munged
mapfile -t lines < <(tac "$PIDS")
for line in "${lines[@]}"; do
  read -r name pid <<<"$line"
  [ -n "${pid:-}" ] || continue
  # a PID of an earlier run may have been reused by another process: only kill the daemon itself
  comm=$(cat "/proc/$pid/comm" 2>/dev/null || true)
  if [ -n "$comm" ] && [ "$comm" != "$name" ]; then
    echo "stop_slurm: PID $pid is now '$comm', not $name: left alone" >&2
    continue
  fi
  if kill -0 "$pid" 2>/dev/null; then
    kill -TERM "$pid" 2>/dev/null
    for _ in $(seq 1 40); do kill -0 "$pid" 2>/dev/null || break; sleep 0.25; done
    if kill -0 "$pid" 2>/dev/null; then
      echo "stop_slurm: $name ($pid) ignored SIGTERM; SIGKILL" >&2
      kill -KILL "$pid" 2>/dev/null
    fi
    # reap: wait works only for our own children; otherwise poll until the PID is gone
    for _ in $(seq 1 20); do kill -0 "$pid" 2>/dev/null || break; sleep 0.25; done
    echo "stop_slurm: stopped $name ($pid)" >&2
  fi
done
: >"$PIDS"
ours_conf && rm -f "$CONF"
exit 0
