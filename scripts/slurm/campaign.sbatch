#!/usr/bin/env bash
# shipsim-campaign on a Slurm cluster: one MPI rank per task, cases handed out by rank 0 (dynamic
# scheduling, docs/USER_GUIDE.md "Campaigns"). Submit from the repository's top folder:
#
#   sbatch --nodes=4 --ntasks-per-node=32 --time=02:00:00 \
#          scripts/slurm/campaign.sbatch scenarios/campaigns/default_ship_headings.ini out/headings
#
# Arguments: PLAN (the campaign plan) and OUT (the output folder, on a file system every node
# sees; rank 0 alone writes there: cases.csv, campaign.json, timing.json, plots/). The #SBATCH
# lines below are defaults; sbatch's command-line options override them.
#
# Time limit: when the job is killed at its limit, every case already recorded in OUT/cases.csv
# stays there (each row is one write(2), a torn last row is cut off on the next start); submit the
# same command again and it runs only the cases still missing. A case that throws or blows up is
# recorded as an error row and the campaign goes on.
#
#SBATCH --job-name=shipsim-campaign
#SBATCH --nodes=1
#SBATCH --ntasks-per-node=2          # one rank per core; each rank runs one case at a time
#SBATCH --cpus-per-task=1
#SBATCH --time=01:00:00
#SBATCH --output=shipsim-campaign-%j.out   # the progress line and the final summary
set -eu
plan=${1:?usage: sbatch scripts/slurm/campaign.sbatch PLAN OUT}
out=${2:?usage: sbatch scripts/slurm/campaign.sbatch PLAN OUT}
root=${SHIPSIM_ROOT:-${SLURM_SUBMIT_DIR:-$(pwd)}}
bin=${SHIPSIM_BIN_DIR:-$root/build/bin}
mkdir -p "$out"

# Validate the plan once before any rank starts (a bad plan: one line, exit 2).
"$bin/shipsim-campaign" --plan "$plan" --out "$out" --max-cases 0 --no-plots --quiet > /dev/null

# Open MPI under Slurm: mpirun reads the allocation (nodes, tasks) from Slurm itself. srun can
# start the ranks instead when Slurm's PMI support matches the MPI build: srun --mpi=pmix ...
launcher=(mpirun --bind-to core)
[ "$(id -u)" = 0 ] && launcher+=(--allow-run-as-root)   # containers that run jobs as root
if [ -z "${SLURM_JOB_ID:-}" ]; then
  # Outside Slurm (a dry run on a workstation): as many ranks as cores, oversubscribing if needed.
  launcher=(mpirun --oversubscribe --bind-to none -n "$(nproc)")
  [ "$(id -u)" = 0 ] && launcher+=(--allow-run-as-root)
fi
echo "shipsim-campaign: job ${SLURM_JOB_ID:-none} on ${SLURM_JOB_NODELIST:-$(hostname)}," \
     "${SLURM_NTASKS:-$(nproc)} ranks; plan $plan; output $out"
exec "${launcher[@]}" "$bin/shipsim-campaign" --threads 1 --plan "$plan" --out "$out"
