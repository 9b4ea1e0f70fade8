#!/usr/bin/env bash
# A private one-node Slurm cluster on this machine, for scripts/slurm/test.sh (and for trying
# scripts/slurm/submit.sh by hand). Not for a real cluster: there the site runs Slurm.
#
#   bash scripts/slurm/local_cluster.sh start    # install slurm-wlm + munge if missing, start, wait for idle
#   export SLURM_CONF=/tmp/coresim-slurm/slurm.conf   # then sbatch, squeue, sinfo talk to it
#   bash scripts/slurm/local_cluster.sh status   # exit 0 if it is running
#   bash scripts/slurm/local_cluster.sh stop     # cancel its jobs, stop its daemons
#
# Everything lives in one folder, $CORESIM_SLURM_DIR (default /tmp/coresim-slurm): slurm.conf, a munge
# key, munged's socket, the controller's state, slurmd's spool, the logs, and jobcomp.log (one line per
# finished job). /etc/slurm and /etc/munge are not touched, and no system service is started or stopped:
# the cluster has its own munged on its own socket, and the clients find it through SLURM_CONF.
# Daemons run as root (munged, slurmctld, slurmd; SlurmUser=SlurmdUser=root); jobs run as the submitting
# user. Not root: `sudo -n` is used (non-interactive); without passwordless sudo, start says why and
# exits 77. Installs Debian's slurm-wlm and munge with apt-get if they are missing (scripts/setup.sh does
# not install them: only this script needs them).
#
# Ports: slurmctld 6817, slurmd 6818 (CORESIM_SLURMCTLD_PORT, CORESIM_SLURMD_PORT to change them). Both
# must be free: a machine that already runs Slurm on them is left alone (exit 77).
#
# Exit status of start: 0 running and idle; 77 this machine cannot run it (the reason is printed:
# no root or sudo, packages not installable, a port taken, a daemon refused to start); 1 anything else
# (a daemon started but the node did not become idle: a bug here; the logs are printed).
set -euo pipefail

DIR="${CORESIM_SLURM_DIR:-/tmp/coresim-slurm}"
CTLD_PORT="${CORESIM_SLURMCTLD_PORT:-6817}"
SLURMD_PORT="${CORESIM_SLURMD_PORT:-6818}"
CONF="$DIR/slurm.conf"
NODE=localhost
export SLURM_CONF="$CONF"

say() { echo "local_cluster: $*" >&2; }
cannot() { say "cannot start here: $*"; exit 77; }

sudo=""
need_root() {
  if [ "$(id -u)" -ne 0 ]; then
    if command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
      sudo="sudo -n"
    else
      cannot "not root, and no passwordless sudo (the daemons must run as root)"
    fi
  fi
}

# PID from a pidfile, printed only if that process is alive and has the expected name.
live_pid() { # pidfile name
  local pid
  pid=$(cat "$1" 2>/dev/null) || return 1
  [ -n "$pid" ] && [ -r "/proc/$pid/comm" ] && [ "$(cat "/proc/$pid/comm")" = "$2" ] || return 1
  echo "$pid"
}

port_in_use() { (exec 3<>"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }

node_state() { sinfo -h -N -n "$NODE" -o '%t' 2>/dev/null | head -n 1; }

show_logs() {
  local f
  for f in munged.log slurmctld.log slurmd.log; do
    [ -f "$DIR/$f" ] || continue
    echo "---- $DIR/$f (last 15 lines)" >&2
    $sudo tail -n 15 "$DIR/$f" >&2 || true
  done
}

install_packages() {
  local missing=() p
  for p in slurm-wlm munge; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  command -v apt-get >/dev/null 2>&1 || cannot "${missing[*]} not installed and no apt-get to install them"
  say "installing ${missing[*]}"
  # The packages' postinst scripts try to start the system services; in a container policy-rc.d
  # usually refuses (harmless). Either way this script starts its own daemons with its own config.
  $sudo apt-get update -qq >/dev/null 2>&1 || cannot "apt-get update failed (no network or registry?)"
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" \
    >"${TMPDIR:-/tmp}/coresim-slurm-apt.log" 2>&1 \
    || { tail -n 20 "${TMPDIR:-/tmp}/coresim-slurm-apt.log" >&2; cannot "apt-get install ${missing[*]} failed"; }
}

write_conf() {
  # Sockets, cores, threads and memory as slurmd itself sees them (`slurmd -C`), so the node is not
  # drained for "Low RealMemory" or a CPU count mismatch.
  local hw
  hw=$($sudo slurmd -C 2>/dev/null | head -n 1 | sed -e 's/^NodeName=[^ ]* //') || true
  case "$hw" in
    *CPUs=*RealMemory=*) ;;
    *) hw="CPUs=$(nproc) RealMemory=$(( $(awk '/^MemTotal:/ {print $2}' /proc/meminfo) / 1024 ))" ;;
  esac
  $sudo tee "$CONF" >/dev/null <<EOF
# Written by scripts/slurm/local_cluster.sh: a private one-node test cluster. Regenerated on each start.
ClusterName=coresim-local
SlurmctldHost=$NODE(127.0.0.1)
SlurmctldPort=$CTLD_PORT
SlurmdPort=$SLURMD_PORT
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$DIR/munge/munge.socket
StateSaveLocation=$DIR/state
SlurmdSpoolDir=$DIR/spool
SlurmctldPidFile=$DIR/slurmctld.pid
SlurmdPidFile=$DIR/slurmd.pid
SlurmctldLogFile=$DIR/slurmctld.log
SlurmdLogFile=$DIR/slurmd.log
# No cgroups: plain process tracking, no task binding (works in a container without systemd).
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
# No slurmdbd, so no sacct: one line per finished job goes to jobcomp.log, and finished jobs stay
# visible to 'scontrol show job' for MinJobAge seconds.
JobCompType=jobcomp/filetxt
JobCompLoc=$DIR/jobcomp.log
MinJobAge=900
# Cores are the consumable; memory is not tracked (else each job would get the whole node's memory
# and the shards would run one after another).
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
# Schedule at once on submit and on job end (default: batch jobs may wait up to 3 s).
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
MpiDefault=none
ReturnToService=2
SlurmdTimeout=60
NodeName=$NODE NodeAddr=127.0.0.1 $hw State=UNKNOWN
PartitionName=local Nodes=$NODE Default=YES MaxTime=INFINITE State=UP
EOF
}

start() {
  need_root
  if live_pid "$DIR/slurmctld.pid" slurmctld >/dev/null && live_pid "$DIR/slurmd.pid" slurmd >/dev/null; then
    say "already running (SLURM_CONF=$CONF)"
    wait_idle
    return 0
  fi
  install_packages
  local p
  for p in "$CTLD_PORT" "$SLURMD_PORT"; do
    port_in_use "$p" && cannot "port $p on 127.0.0.1 is in use (another Slurm? set CORESIM_SLURMCTLD_PORT/CORESIM_SLURMD_PORT)"
  done
  if [ -e "$DIR" ] && [ "$($sudo stat -c %u "$DIR")" != 0 ]; then
    cannot "$DIR exists and is not owned by root; remove it or set CORESIM_SLURM_DIR"
  fi
  local t0=$SECONDS
  # munged insists the socket's folder is world-searchable and the key's folders not world-writable.
  $sudo mkdir -p "$DIR/munge"
  $sudo chmod 0755 "$DIR" "$DIR/munge"
  # A fresh controller state, spool and job log each start (job ids start at 1 again); key, logs stay.
  $sudo rm -rf "$DIR/state" "$DIR/spool" "$DIR/jobcomp.log"
  $sudo mkdir -p "$DIR/state" "$DIR/spool"
  if ! $sudo test -s "$DIR/munge.key"; then
    say "creating munge key $DIR/munge.key"
    if command -v mungekey >/dev/null 2>&1; then
      $sudo mungekey --create --keyfile="$DIR/munge.key"
    else
      $sudo dd if=/dev/urandom of="$DIR/munge.key" bs=1024 count=1 status=none
    fi
  fi
  $sudo chmod 0600 "$DIR/munge.key"
  write_conf

  if ! live_pid "$DIR/munge/munged.pid" munged >/dev/null; then
    $sudo munged --socket="$DIR/munge/munge.socket" --key-file="$DIR/munge.key" \
      --pid-file="$DIR/munge/munged.pid" --seed-file="$DIR/munge/munged.seed" \
      --log-file="$DIR/munged.log" \
      || { show_logs; cannot "munged did not start (see $DIR/munged.log above)"; }
  fi
  munge -n -S "$DIR/munge/munge.socket" | unmunge -S "$DIR/munge/munge.socket" >/dev/null 2>&1 \
    || { show_logs; cannot "munged started but a credential does not round-trip"; }

  # Both daemons fork into the background once they have read their config; their logs tell the rest.
  $sudo env SLURM_CONF="$CONF" slurmctld -f "$CONF" \
    || { show_logs; cannot "slurmctld did not start (see $DIR/slurmctld.log above)"; }
  $sudo env SLURM_CONF="$CONF" slurmd -f "$CONF" -N "$NODE" \
    || { show_logs; cannot "slurmd did not start (see $DIR/slurmd.log above)"; }
  wait_idle
  say "running, node idle after $((SECONDS - t0)) s (SLURM_CONF=$CONF)"
}

wait_idle() {
  local i s=""
  for i in $(seq 1 120); do
    s=$(node_state || true)
    [ "$s" = idle ] && return 0
    # A daemon that died after forking (bad config, port bound meanwhile) shows up here.
    if ! live_pid "$DIR/slurmctld.pid" slurmctld >/dev/null && [ "$i" -gt 10 ]; then
      show_logs; cannot "slurmctld exited after starting (see $DIR/slurmctld.log above)"
    fi
    if ! live_pid "$DIR/slurmd.pid" slurmd >/dev/null && [ "$i" -gt 10 ]; then
      show_logs; cannot "slurmd exited after starting (see $DIR/slurmd.log above)"
    fi
    sleep 0.5
  done
  say "the node did not become idle within 60 s (state '${s:-unknown}')"
  sinfo -R >&2 || true
  show_logs
  exit 1
}

stop_pid() { # pidfile name
  local pid i
  pid=$(live_pid "$1" "$2") || return 0
  $sudo kill -TERM "$pid" 2>/dev/null || true
  for i in $(seq 1 50); do
    [ -d "/proc/$pid" ] || return 0
    sleep 0.1
  done
  say "$2 (pid $pid) did not stop on SIGTERM; sending SIGKILL"
  $sudo kill -KILL "$pid" 2>/dev/null || true
}

stop() {
  if ! live_pid "$DIR/slurmctld.pid" slurmctld >/dev/null && ! live_pid "$DIR/slurmd.pid" slurmd >/dev/null \
    && ! live_pid "$DIR/munge/munged.pid" munged >/dev/null; then
    say "not running"
    return 0
  fi
  need_root
  local ctld i
  if ctld=$(live_pid "$DIR/slurmctld.pid" slurmctld); then
    # Every job on this private cluster is the test's: cancel them so no slurmstepd outlives slurmd.
    local jobs
    jobs=$(squeue -h -o '%A' 2>/dev/null || true)
    if [ -n "$jobs" ]; then
      say "cancelling jobs: $(tr "\n" " " <<<"$jobs")"
      # shellcheck disable=SC2086
      $sudo env SLURM_CONF="$CONF" scancel $jobs 2>/dev/null || true
      for i in $(seq 1 50); do
        [ -z "$(squeue -h -o '%A' 2>/dev/null)" ] && break
        sleep 0.2
      done
    fi
    # Asks slurmctld and every slurmd to exit (and save state).
    $sudo env SLURM_CONF="$CONF" timeout 10 scontrol shutdown >/dev/null 2>&1 || true
    for i in $(seq 1 50); do
      [ -d "/proc/$ctld" ] || break
      sleep 0.1
    done
  fi
  stop_pid "$DIR/slurmctld.pid" slurmctld
  stop_pid "$DIR/slurmd.pid" slurmd
  stop_pid "$DIR/munge/munged.pid" munged
  say "stopped"
}

status() {
  local s
  if live_pid "$DIR/slurmctld.pid" slurmctld >/dev/null && live_pid "$DIR/slurmd.pid" slurmd >/dev/null; then
    s=$(node_state || true)
    say "running (SLURM_CONF=$CONF), node ${s:-not answering}"
    return 0
  fi
  say "not running"
  return 3
}

case "${1:-}" in
  start) start ;;
  stop) stop ;;
  status) status ;;
  *) echo "usage: $0 start|stop|status" >&2; exit 2 ;;
esac
