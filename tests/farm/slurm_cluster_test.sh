#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# A real single-node Slurm cluster on this machine renders a job through `noisefarm farm slurm
# --submit`: 24 frames in 4 array tasks, one failing its first run with a retryable exit status
# and requeued, then the dependent preview task. Every frame must equal the same frame rendered
# locally in one process. Exits 77 (CTest: skipped), saying why, where
# Slurm cannot run here; never passes without a cluster.
#
# Usage: slurm_cluster_test.sh NOISEFARM_EXECUTABLE
set -euo pipefail

noisefarm=$(realpath "$1")
source "$(dirname "$0")/../support/script_test.sh"

for program in slurmctld slurmd sbatch squeue scontrol sinfo munged munge unmunge idiff; do
  command -v "$program" > /dev/null ||
    skip "$program is not installed (scripts/setup.sh --ci installs Slurm and munge)"
done
[ "$(id -u)" -eq 0 ] || skip "slurmd and munged are started as root here, and this is uid $(id -u)"
[ -r /etc/munge/munge.key ] || skip "/etc/munge/munge.key is missing (the munge package makes it)"

tmp=$(mktemp -d /tmp/noisefarm-slurm.XXXXXX)
chmod 755 "$tmp"
started_munged=no

# Stops what this script started, by the PIDs the daemons wrote (never by name).
stop() {
  local pid_file pid
  for pid_file in "$tmp/slurmd.pid" "$tmp/slurmctld.pid"; do
    [ -s "$pid_file" ] || continue
    pid=$(cat "$pid_file")
    kill "$pid" 2> /dev/null || continue
    for _ in $(seq 100); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
  done
  if [ "$started_munged" = yes ] && [ -s /run/munge/munged.pid ]; then
    pid=$(cat /run/munge/munged.pid)
    kill "$pid" 2> /dev/null || true
    for _ in $(seq 100); do kill -0 "$pid" 2> /dev/null || break; sleep 0.1; done
  fi
  rm -rf "$tmp"
}
trap stop EXIT

# Polls `condition` (a command) every 0.2 s for up to `seconds`; false when it never held.
wait_for() {
  local seconds=$1
  shift
  for _ in $(seq $((seconds * 5))); do
    "$@" > /dev/null 2>&1 && return 0
    sleep 0.2
  done
  return 1
}

# Prints the daemons' logs, for a failure's diagnosis.
show_logs() {
  for log in "$tmp"/slurmctld.log "$tmp"/slurmd.log "$tmp"/work/*.log; do
    [ -f "$log" ] || continue
    echo "----- $log (last 30 lines)"
    tail -n 30 "$log"
  done
}

# 1. munge: the cluster's authentication. Reuse a running munged, else start one.
if ! munge -n 2> /dev/null | unmunge > /dev/null 2>&1; then
  mkdir -p /run/munge && chown munge:munge /run/munge
  runuser -u munge -- /usr/sbin/munged 2> "$tmp/munged.err" ||
    skip "munged does not start: $(cat "$tmp/munged.err")"
  started_munged=yes
  wait_for 10 bash -c 'munge -n | unmunge' || skip "munged started but does not answer"
fi

# 2. The cluster's configuration, every path in the temporary folder, on ports of its own.
memory_mib=$(($(awk '/MemAvailable/ { print $2 }' /proc/meminfo) / 1024 / 2))
cat > "$tmp/slurm.conf" << EOF
ClusterName=nftest
SlurmctldHost=localhost
SlurmctldPort=16817
SlurmdPort=16818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/filetxt
JobCompLoc=$tmp/jobcomp.txt
SlurmctldTimeout=30
SlurmdTimeout=30
MinJobAge=300
NodeName=localhost CPUs=$(nproc) RealMemory=$memory_mib State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
mkdir -p "$tmp/state" "$tmp/spool" "$tmp/work"
export SLURM_CONF=$tmp/slurm.conf

# 3. The controller, then the node daemon; wait until the node is idle.
slurmctld 2> "$tmp/slurmctld.err" || skip "slurmctld does not start: $(cat "$tmp/slurmctld.err")"
wait_for 20 bash -c 'scontrol ping | grep -q UP' || {
  show_logs
  skip "slurmctld started but \`scontrol ping\` does not answer UP"
}
slurmd -N localhost 2> "$tmp/slurmd.err" || skip "slurmd does not start: $(cat "$tmp/slurmd.err")"
wait_for 30 bash -c 'sinfo -h -o %T | grep -q idle' || {
  show_logs
  skip "slurmd started but the node never became idle: $(sinfo -h -o '%T %E' 2>&1)"
}
echo "cluster up: $(sinfo -h -o '%P %D %T %c CPUs')"

# 4. The job: 24 small frames in 4 chunks, with an MP4 preview made by the dependent task.
cd "$tmp/work"
cat > job.toml << 'EOF'
[pattern]
type = "fbm"
octaves = 4
[pattern.noise]
type = "simplex"
[output]
width = 96
height = 54
path = "frames/n.####.exr"
[preview]
png = true
mp4 = true
gif = false
EOF
# The noisefarm the nodes run fails task 2's first run with exit status 1, as a device fault
# would: the task must requeue itself and complete on its second run.
cat > flaky-noisefarm << EOF
#!/bin/bash
if [[ \$1 == render && \$SLURM_ARRAY_TASK_ID == 2 && ! -e task-2-failed ]]; then
  touch task-2-failed
  echo "flaky-noisefarm: failing task 2's first run" >&2
  exit 1
fi
exec "$noisefarm" "\$@"
EOF
chmod +x flaky-noisefarm
submitted=$("$noisefarm" farm slurm job.toml --frames 1-24 --chunks 4 --time 0:10:00 \
  --cpus-per-task 1 --executable "$tmp/work/flaky-noisefarm" --submit)
echo "$submitted"
ids=$(awk '/^submitted/ { print $2 }' <<< "$submitted")
[ "$(wc -w <<< "$ids")" -eq 2 ] || fail "expected an array job and a preview job, got: $submitted"

# 5. Wait until both jobs have left the queue (sacct needs a database: squeue is polled).
for id in $ids; do
  wait_for 240 bash -c "[ -z \"\$(squeue -h -j $id 2> /dev/null)\" ]" || {
    show_logs
    fail "job $id still queued or running after 240 s: $(squeue -h -j "$id")"
  }
done
grep -c "JobState=COMPLETED" "$tmp/jobcomp.txt" > /dev/null || {
  show_logs
  fail "no task completed (jobcomp: $(cat "$tmp/jobcomp.txt" 2> /dev/null))"
}
# Task 2's first run ends requeued (jobcomp records it as PENDING, Slurm 22's word for a run
# that went back to the queue), every other run completed. Slurm holds a requeued task for
# about two minutes before it runs again.
if grep -v "JobState=COMPLETED" "$tmp/jobcomp.txt" | grep -Ev "JobState=(REQUEUED|PENDING)" |
  grep -q JobState; then
  show_logs
  fail "a task did not complete: $(grep -v 'JobState=COMPLETED' "$tmp/jobcomp.txt")"
fi
tasks=$(grep -c "JobState=COMPLETED" "$tmp/jobcomp.txt")
[ "$tasks" -eq 5 ] || fail "expected 4 array tasks and 1 preview task completed, got $tasks"
[ -e task-2-failed ] || fail "task 2 never ran its failing first run"
grep -q "requeued (run 2 of at most 3)" noisefarm-job-*_2.log ||
  fail "task 2's log does not say it was requeued: $(cat noisefarm-job-*_2.log)"
grep -q "Progress: 100%" noisefarm-job-*_2.log || fail "task 2's second run did not finish"

# 6. Every frame is there and equals the same frame rendered locally in one process.
mkdir local
(cd local && cp ../job.toml . && "$noisefarm" --quiet render job.toml --frames 1-24 --preview none)
for frame in $(seq -f %04g 1 24); do
  [ -f "frames/n.$frame.exr" ] || { show_logs; fail "frame $frame was not written"; }
  idiff -fail 0 -failpercent 0 -warn 0 "frames/n.$frame.exr" "local/frames/n.$frame.exr" \
    > idiff.log 2>&1 || fail "frame $frame differs from the local render: $(cat idiff.log)"
done
[ -f frames/n.mp4 ] || { show_logs; fail "the preview task made no frames/n.mp4"; }
[ -f frames/n.0001.png ] || fail "no PNG preview of the first frame"
grep -q "Progress: 100%" noisefarm-job-*_4.log || fail "the last task's log has no Progress: 100%"
echo "PASSED: 24 frames in 4 Slurm array tasks (one requeued after exit 1) equal one local render;"
echo "        the preview task made the MP4"
