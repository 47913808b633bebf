#!/usr/bin/env bash
# The one way recipes run parallel jobs (Kaldi's run.pl / slurm.pl in one file).
#
#   recipes/utils/run_jobs.sh JOB=1:N LOG COMMAND...
#
# Runs COMMAND N times with every "JOB" in LOG and in the arguments replaced by the job
# number, each job's stdout and stderr into its LOG; waits for all and fails (naming the logs
# of the failed jobs) if any failed. GLOSSA_CMD chooses where:
#   local (default)  background processes on this machine
#   slurm            one Slurm array job, srun-free: sbatch --array=1-N --wait, with
#                    GLOSSA_SLURM_OPTS (e.g. "-p cpu --mem=2G") passed to sbatch
set -euo pipefail
[ $# -ge 3 ] || { sed -n '4p' "$0" >&2; exit 2; }
range=$1 log=$2
shift 2
[[ "$range" =~ ^JOB=1:([0-9]+)$ ]] || { echo "$0: expected JOB=1:N, got $range" >&2; exit 2; }
n=${BASH_REMATCH[1]}
mkdir -p "$(dirname "$log")"
case "${GLOSSA_CMD:-local}" in
  local)
    pids=()
    for j in $(seq "$n"); do
      args=()
      for a in "$@"; do args+=("${a//JOB/$j}"); done
      ( "${args[@]}" ) > "${log//JOB/$j}" 2>&1 &
      pids+=($!)
    done
    failed=()
    for j in $(seq "$n"); do wait "${pids[$((j - 1))]}" || failed+=("${log//JOB/$j}"); done
    ;;
  slurm)
    script=$(mktemp)
    { echo '#!/usr/bin/env bash'; echo 'j=$SLURM_ARRAY_TASK_ID'
      printf 'exec > "%s" 2>&1\n' "${log//JOB/\$j}"
      printf '%q ' "$@" | sed 's/JOB/$j/g'; echo
      printf 'echo $? > "%s.rc"\n' "${log//JOB/\$j}"; } > "$script"
    # shellcheck disable=SC2086
    sbatch --array=1-"$n" --wait ${GLOSSA_SLURM_OPTS:-} "$script" >/dev/null || true
    rm -f "$script"
    failed=()
    for j in $(seq "$n"); do
      [ "$(cat "${log//JOB/$j}.rc" 2>/dev/null)" = 0 ] || failed+=("${log//JOB/$j}")
    done
    ;;
  *) echo "$0: GLOSSA_CMD must be local or slurm" >&2; exit 2 ;;
esac
if [ ${#failed[@]} -gt 0 ]; then
  echo "$0: ${#failed[@]} of $n jobs failed; see ${failed[*]}" >&2
  exit 1
fi
# SPDX-License-Identifier: GPL-3.0-or-later
