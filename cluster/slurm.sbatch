#!/usr/bin/env bash
# SLURM batch job: the paper-scale run (configs/paper.toml) on 64 ranks, resumed from its
# checkpoint when the job is submitted again (after a time limit, a node failure or a cancel).
#
#   sbatch cluster/slurm.sbatch                       # first submission starts the run
#   sbatch cluster/slurm.sbatch                       # any later one continues it
#   sbatch --dependency=afterany:<jobid> cluster/slurm.sbatch   # queue the continuation now
#
# Environment knobs: RUN (run folder), CONFIG, BIN (folder of the binaries), LAUNCH (the MPI
# launcher; `srun` needs SLURM built with PMIx for your MPI, `mpirun` works inside the
# allocation with OpenMPI and MPICH).
#SBATCH --job-name=evobiped-paper
#SBATCH --ntasks=64
#SBATCH --cpus-per-task=1
#SBATCH --time=24:00:00
#SBATCH --output=evobiped-%j.log
#SBATCH --open-mode=append
#SBATCH --requeue
set -euo pipefail
cd "${SLURM_SUBMIT_DIR:-.}"

RUN=${RUN:-runs/paper-seed1}
CONFIG=${CONFIG:-configs/paper.toml}
BIN=${BIN:-target/release}
LAUNCH=${LAUNCH:-mpirun}

if [ -f "$RUN/run.json" ]; then
  # The folder holds a run: continue from its last finished generation (bit-exact).
  ARGS=(--resume "$RUN")
else
  ARGS=(--config "$CONFIG" --out "$RUN")
fi
echo "$(date -u +%FT%TZ) job ${SLURM_JOB_ID:-?}: ${ARGS[*]} on ${SLURM_NTASKS:-64} ranks"

# Rank 0 breeds and writes $RUN; ranks 1..63 simulate. Progress lines go to the job log.
exec "$LAUNCH" -np "${SLURM_NTASKS:-64}" "$BIN/evobiped-master" "${ARGS[@]}"
