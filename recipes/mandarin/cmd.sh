# Where the recipe's jobs run: every parallel stage goes through this command, Kaldi's
# contract (recipes/utils/run_jobs.sh [options] JOB=1:N LOG COMMAND...; docs/cluster.md).
# Local background processes by default; --cmd "..." on run.sh's command line overrides it.
# On a Slurm cluster, for example:
#   cmd="$root/recipes/utils/run_jobs.sh --backend slurm --mem 2G --time 1:00:00"
# On Grid Engine:
#   cmd="$root/recipes/utils/run_jobs.sh --backend sge --mem 2G"
cmd="$root/recipes/utils/run_jobs.sh"
# SPDX-License-Identifier: GPL-3.0-or-later
