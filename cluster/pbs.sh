#!/usr/bin/env bash
# PBS / Torque / OpenPBS job: the paper-scale run (configs/paper.toml) on 8 nodes x 8 cores,
# resumed from its checkpoint when the job is submitted again.
#
#   qsub cluster/pbs.sh                      # starts the run, or continues it
#   qsub -W depend=afterany:<jobid> cluster/pbs.sh   # queue the continuation now
#
# Environment knobs (qsub -v RUN=...,CONFIG=...): RUN, CONFIG, BIN, as in slurm.sbatch.
#PBS -N evobiped-paper
#PBS -l nodes=8:ppn=8
#PBS -l walltime=24:00:00
#PBS -j oe
#PBS -r y
set -euo pipefail
cd "${PBS_O_WORKDIR:-.}"

RUN=${RUN:-runs/paper-seed1}
CONFIG=${CONFIG:-configs/paper.toml}
BIN=${BIN:-target/release}
NP=$(wc -l < "${PBS_NODEFILE:?PBS_NODEFILE is not set: submit with qsub}")

if [ -f "$RUN/run.json" ]; then
  ARGS=(--resume "$RUN")
else
  ARGS=(--config "$CONFIG" --out "$RUN")
fi
echo "$(date -u +%FT%TZ) job ${PBS_JOBID:-?}: ${ARGS[*]} on $NP ranks"

exec mpirun --hostfile "$PBS_NODEFILE" -np "$NP" "$BIN/evobiped-master" "${ARGS[@]}"
