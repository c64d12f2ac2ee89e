#!/bin/sh
# Throughput of sharded `vkphong batch` (BENCHMARKS.md, "Shards on a scheduler"): frames per
# CPU-second and wall time of one process against 2 and 4 array tasks run at once on this machine
# (each with the SLURM_ARRAY_TASK_* environment an array task gets), for the golden batch job file
# (tests/data/batch/jobs.json, 11 frames) and a generated one of 40 jobs of 25 frames at 96x54;
# then the folder diff of the 1,000 frames against the 4 shard folders (the merge).
#
#   tools/bench_shards.sh BUILD_DIR WORK_DIR [ROUNDS]
set -eu
V=$(realpath "$1")/vkphong
SRC=$(cd "$(dirname "$0")/.." && pwd)
WORK=$(realpath -m "$2")
ROUNDS=${3:-3}
rm -rf "$WORK" && mkdir -p "$WORK" && cd "$WORK"
python3 - <<'PY'
import json
jobs = [{"output": f"j{j:02d}/f_%02d.png", "frames": 25, "fps": 10, "time": j * 0.1} for j in range(40)]
json.dump({"version": 1, "defaults": {"size": "96x54"}, "jobs": jobs}, open("frames1000.json", "w"), indent=1)
PY

# run JOBS TASKS: the tasks at once; prints "wall_s cpu_s" (cpu: user + system of every task).
run() {
  rm -rf out && mkdir out
  start=$(date +%s.%N)
  i=0
  while [ $i -lt "$2" ]; do
    SLURM_ARRAY_TASK_ID=$i SLURM_ARRAY_TASK_MIN=0 SLURM_ARRAY_TASK_COUNT=$2 \
      /usr/bin/time -f "%U %S" -o "cpu.$i" "$V" batch "$1" --quiet --output-dir "out/$i" > /dev/null 2>&1 &
    i=$((i + 1))
  done
  wait
  end=$(date +%s.%N)
  cat cpu.* | awk -v wall="$(echo "$end - $start" | bc)" '{ cpu += $1 + $2 } END { printf "%.2f %.2f\n", wall, cpu }'
  rm -f cpu.*
}

for file in "$SRC/tests/data/batch/jobs.json" frames1000.json; do
  frames=$(python3 -c "import json,sys; print(sum(j.get('frames', 1) for j in json.load(open(sys.argv[1]))['jobs']))" "$file")
  for tasks in 1 2 4; do
    r=1
    while [ "$r" -le "$ROUNDS" ]; do
      set -- $(run "$file" $tasks)
      echo "$(basename "$file") frames $frames tasks $tasks wall $1 s cpu $2 s frames/cpu-s $(echo "scale=1; $frames / $2" | bc)"
      r=$((r + 1))
    done
  done
done
# The merge: the last run's 4 shard folders against one unsharded run.
mv out shards && "$V" batch frames1000.json --quiet --output-dir goldens > /dev/null
r=1
while [ "$r" -le "$ROUNDS" ]; do
  /usr/bin/time -f "merge 1000 images wall %e s cpu %U+%S s" "$V" diff goldens shards/0 shards/1 shards/2 shards/3 \
    --junit results.xml --report report.html > /dev/null
  r=$((r + 1))
done
