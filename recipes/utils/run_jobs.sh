#!/usr/bin/env bash
# The one way recipes run parallel jobs: Kaldi's run.pl and slurm.pl behind one interface.
#
#   recipes/utils/run_jobs.sh [options] JOB=1:N LOG COMMAND...
#   recipes/utils/run_jobs.sh [options] LOG COMMAND...          (one job)
#
# Runs COMMAND N times with every "JOB" in LOG and in the arguments replaced by the job
# number; each job's stdout and stderr go to its LOG, between a header (the command, where and
# when it started) and a footer (its exit status and when it ended), as Kaldi writes them.
# Waits for all; if any failed, prints which and their logs and exits 1. A job has succeeded
# only if it wrote its status file (0) as its last act: a job the scheduler cancelled, killed
# or lost has none, whatever the scheduler's own exit code says. A recipe chooses the backend
# in its cmd.sh or with --cmd "recipes/utils/run_jobs.sh --backend slurm --mem 2G".
#
# Options:
#   --backend local|slurm|sge  local: background processes here [local]; slurm: one array
#                           job (sbatch --array), its status polled with squeue; sge: one
#                           Grid Engine array job (qsub -t 1-N -sync y)
#   --max-jobs-run K        at most K jobs at once (local: here; slurm: --array=...%K;
#                           sge: -tc K) [all]
#   --num-threads T         CPUs per job (slurm: --cpus-per-task; sge: -pe smp T) [1]
#   --mem SIZE              memory per job, e.g. 2G (slurm: --mem; sge: -l mem_free=SIZE)
#                           [the cluster's default]
#   --time LIMIT            wall time per job, e.g. 1:00:00 (slurm: --time; sge: -l h_rt)
#                           [the cluster's]
#   --partition NAME        Slurm partition (-p) or Grid Engine queue (-q) [the cluster's default]
#   --poll SECONDS          how often the Slurm backend looks at its jobs [1]
set -euo pipefail
usage() { sed -n '4,5p' "$0" | sed 's/^# *//' >&2; exit 2; }

backend=local max_jobs=0 threads=1 mem="" time_limit="" partition="" poll=1
while [ $# -gt 0 ]; do
  case "$1" in
    --backend) backend=$2; shift 2 ;;
    --max-jobs-run) max_jobs=$2; shift 2 ;;
    --num-threads) threads=$2; shift 2 ;;
    --mem) mem=$2; shift 2 ;;
    --time) time_limit=$2; shift 2 ;;
    --partition) partition=$2; shift 2 ;;
    --poll) poll=$2; shift 2 ;;
    --*) echo "$0: unknown option $1" >&2; usage ;;
    *) break ;;
  esac
done
case "$backend" in local|slurm|sge) ;; *) echo "$0: --backend must be local, slurm or sge, not '$backend'" >&2; exit 2 ;; esac
[[ "$max_jobs" =~ ^[0-9]+$ ]] || { echo "$0: --max-jobs-run takes a number" >&2; exit 2; }
[[ "$threads" =~ ^[1-9][0-9]*$ ]] || { echo "$0: --num-threads takes a positive number" >&2; exit 2; }
n=1
if [[ "${1:-}" =~ ^JOB=1:([0-9]+)$ ]]; then
  n=${BASH_REMATCH[1]}
  shift
elif [[ "${1:-}" =~ ^[A-Za-z]+= ]]; then
  echo "$0: expected JOB=1:N, got $1" >&2; exit 2
fi
[ $# -ge 2 ] || usage
[ "$n" -ge 1 ] || { echo "$0: JOB=1:$n runs no job" >&2; exit 2; }
log=$1
shift
logdir=$(dirname "$log")
mkdir -p "$logdir"
logdir=$(cd "$logdir" && pwd)
log=$logdir/$(basename "$log")
log_of() { echo "${log//JOB/$1}"; }

# Where the jobs' exit statuses go (one file each, written last) and the script every job
# runs: the command with JOB replaced by its number, between the log's header and footer.
base=$(basename "${log//JOB/x}" .log)
status_dir=$logdir/q/$base.status
script=$logdir/q/$base.sh
# A rerun starts clean: no status file of an earlier run may stand for a job of this one.
rm -rf "$status_dir"
mkdir -p "$status_dir"
{
  echo '#!/usr/bin/env bash'
  echo 'j=${SLURM_ARRAY_TASK_ID:-${SGE_TASK_ID:-$1}}'
  printf 'args=('; printf ' %q' "$@"; echo ' )'
  printf 'log=%q\n' "$log"
  printf 'status=%q/$j\n' "$status_dir"
  printf 'threads=%q\n' "$threads"
  cat <<'EOF'
args=("${args[@]//JOB/$j}")
log=${log//JOB/$j}
{ printf '#'; printf ' %q' "${args[@]}"; echo; echo "# Running on $(hostname)"; echo "# Started at $(date)"; echo "#"; } > "$log"
start=$(date +%s)
( "${args[@]}" ) >> "$log" 2>&1
rc=$?
end=$(date +%s)
echo "# Accounting: time=$((end - start)) threads=$threads" >> "$log"
echo "# Ended (code $rc) at $(date), elapsed time $((end - start)) seconds" >> "$log"
echo "$rc" > "$status.tmp" && mv "$status.tmp" "$status"
exit "$rc"
EOF
} > "$script"

failed=()
case "$backend" in
  local)
    running=0
    for j in $(seq "$n"); do
      if [ "$max_jobs" -gt 0 ] && [ "$running" -ge "$max_jobs" ]; then
        wait -n || true
        running=$((running - 1))
      fi
      bash "$script" "$j" > /dev/null 2>&1 &
      running=$((running + 1))
    done
    wait || true
    ;;
  slurm)
    name=$(basename "$log" .log)
    name=${name//.JOB/}
    array=1-$n
    [ "$max_jobs" -eq 0 ] || array=$array%$max_jobs
    opts=(--parsable --array="$array" --job-name="${name//JOB/}"
          --output=/dev/null --cpus-per-task="$threads")
    [ -n "$mem" ] && opts+=(--mem="$mem")
    [ -n "$time_limit" ] && opts+=(--time="$time_limit")
    [ -n "$partition" ] && opts+=(--partition="$partition")
    if ! id=$(sbatch "${opts[@]}" "$script" 2> "$status_dir/sbatch.err"); then
      echo "$0: sbatch refused the jobs of $log: $(tr '\n' ' ' < "$status_dir/sbatch.err")" >&2
      exit 1
    fi
    id=${id%%;*}
    # until Slurm holds none of the array's tasks
    while [ -n "$(squeue -h -j "$id" -o %i 2>/dev/null)" ]; do sleep "$poll"; done
    ;;
  sge)
    name=$(basename "$log" .log)
    name=${name//.JOB/}
    name=${name//JOB/}
    # a job name must not start with a digit
    [[ "$name" =~ ^[A-Za-z] ]] || name=j$name
    # -V: the jobs see this environment (PATH to the programs), as sbatch's jobs do; -cwd: here
    opts=(-t "1-$n" -sync y -V -cwd -N "$name" -o /dev/null -e /dev/null -S /bin/bash)
    [ "$max_jobs" -eq 0 ] || opts+=(-tc "$max_jobs")
    [ "$threads" -eq 1 ] || opts+=(-pe smp "$threads")
    [ -n "$mem" ] && opts+=(-l "mem_free=$mem")
    [ -n "$time_limit" ] && opts+=(-l "h_rt=$time_limit")
    [ -n "$partition" ] && opts+=(-q "$partition")
    # -sync y waits for every task; its exit code reflects the scheduler, not always the task
    # (a task removed by qdel gives 0), so only the status files decide below
    rc=0
    qsub "${opts[@]}" "$script" > "$status_dir/qsub.out" 2> "$status_dir/qsub.err" || rc=$?
    echo "$rc" > "$status_dir/qsub.rc"
    if ! grep -q 'has been submitted' "$status_dir/qsub.out"; then
      echo "$0: qsub refused the jobs of $log: $(cat "$status_dir/qsub.err" "$status_dir/qsub.out" | tr '\n' ' ')" >&2
      exit 1
    fi
    ;;
esac
# A job without a status file never finished: cancelled, killed, or its node lost.
for j in $(seq "$n"); do
  [ "$(cat "$status_dir/$j" 2>/dev/null)" = 0 ] || failed+=("$(log_of "$j")")
done
if [ ${#failed[@]} -gt 0 ]; then
  echo "$0: ${#failed[@]} of $n jobs failed; see ${failed[*]}" >&2
  exit 1
fi
# SPDX-License-Identifier: GPL-3.0-or-later
