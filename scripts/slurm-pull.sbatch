#!/bin/bash
# A stylized focus pull as a Slurm array job: each task renders its shard of the frames (stylefocus
# reads SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT itself, counting from SLURM_ARRAY_TASK_MIN),
# resuming whatever an earlier, interrupted attempt wrote. A frame does not depend on the split.
#
#   sbatch --array=0-7 scripts/slurm-pull.sbatch scene.json frames [pull options ...]
#   stylefocus encode 'frames/f_%05d.png' -o pull.mp4 --fps 24        (once all tasks are done)
#
# STYLEFOCUS names the binary (default: stylefocus on PATH).
#SBATCH --job-name=stylefocus-pull
#SBATCH --cpus-per-task=2
#SBATCH --mem=4G
#SBATCH --output=stylefocus-pull-%A_%a.log
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: sbatch --array=0-N scripts/slurm-pull.sbatch SCENE OUTDIR [pull options ...]" >&2
  exit 2
fi
: "${SLURM_ARRAY_TASK_ID:?not an array task: submit with sbatch --array=0-N}"
: "${SLURM_ARRAY_TASK_COUNT:?not an array task: submit with sbatch --array=0-N}"
scene=$1 out=$2
shift 2
mkdir -p "$out"
exec "${STYLEFOCUS:-stylefocus}" pull "$scene" -o "$out/f_%05d.png" --resume "$@"
