#!/bin/bash
# Run a USER-PLANTCELL drying input with checkpoints, or continue it from its last checkpoint.
#
#   tools/resume_drying.sh [--fresh] [--name NAME] INPUT STEPS [lmp arguments ...]
#
# INPUT is a drying input that includes examples/common/in.drying_run (the drying and tissue
# examples); STEPS the checkpoint interval in time steps (a restart file is also written at every
# stage end). Run it in the input's folder. The first call starts the job; when the job was
# killed, the same call continues it from the last complete checkpoint named in NAME.checkpoints
# (NAME: the input's output name, by default INPUT without its "in." prefix; give --name when the
# lmp arguments change it). --fresh starts again from the beginning. The stage rows of a resumed
# job equal those of an uninterrupted one (doc/src/fix_plantcell_drying.rst, "Checkpoints").
# Environment: LMP (default: the repository's build/lammps/lmp), MPIRUN (e.g. "mpirun -np 2").
set -euo pipefail

fresh=0
name=""
while [[ $# -gt 0 ]]; do
  case "$1" in
    --fresh) fresh=1; shift ;;
    --name) name="$2"; shift 2 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) break ;;
  esac
done
if [[ $# -lt 2 ]]; then
  echo "usage: $0 [--fresh] [--name NAME] INPUT STEPS [lmp arguments ...]" >&2
  exit 2
fi
input="$1"
steps="$2"
shift 2
if [[ ! -f "$input" ]]; then
  echo "resume_drying.sh: no input file '$input'" >&2
  exit 2
fi
if ! [[ "$steps" =~ ^[1-9][0-9]*$ ]]; then
  echo "resume_drying.sh: the checkpoint interval '$steps' must be a positive number of steps" >&2
  exit 2
fi
[[ -n "$name" ]] || name="$(basename "$input")"; name="${name#in.}"
here="$(cd "$(dirname "$0")/.." && pwd)"
lmp="${LMP:-$here/build/lammps/lmp}"
read -r -a mpirun <<< "${MPIRUN:-}"
manifest="$name.checkpoints"

# a rank of an earlier job in this folder that still runs would write checkpoints beside this one:
# Open MPI gives every rank a process group of its own, so a kill of mpirun alone leaves the
# ranks running (measured: they go on with the schedule); the job's rank 0 holds its log open
folder="$(pwd -P)"
holder="$(find /proc/[0-9]*/fd -maxdepth 1 \( -lname "$folder/log.$name" -o -lname "$folder/log.$name.resumed.*" \) \
  -printf '%h\n' 2>/dev/null | head -n 1 || true)"
if [[ -n "$holder" ]]; then
  pid="${holder#/proc/}"; pid="${pid%/fd}"
  echo "resume_drying.sh: process $pid still writes the log of $name in $folder (a rank of the interrupted job?): kill every process of the job first" >&2
  exit 1
fi

last=""
if [[ $fresh -eq 0 && -s "$manifest" ]]; then
  last="$(grep -v '^#' "$manifest" | tail -n 1 || true)"
fi
if [[ -z "$last" ]]; then
  echo "resume_drying.sh: starting $input, a checkpoint every $steps steps ($manifest)"
  exec "${mpirun[@]}" "$lmp" -in "$input" -var checkpoint "$steps" -log "log.$name" "$@"
fi
read -r step file to_go <<< "$last"
if [[ "$to_go" == 0 ]]; then
  echo "resume_drying.sh: the schedule of $name is done (checkpoint $file at step $step)"
  exit 0
fi
if [[ ! -s "$file" ]]; then
  echo "resume_drying.sh: the checkpoint $file named in $manifest is missing" >&2
  exit 1
fi
# the next checkpoint goes to the other file of the pair
case "$file" in
  *.1) next_slot=2 ;;
  *) next_slot=1 ;;
esac
echo "resume_drying.sh: resuming $input from $file (step $step, $to_go stage(s) to go)"
exec "${mpirun[@]}" "$lmp" -in "$input" -var checkpoint "$steps" -var resume "$file" \
  -var next_slot "$next_slot" -log "log.$name.resumed.$step" "$@"
