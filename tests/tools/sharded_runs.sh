#!/usr/bin/env bash
# Sharded batch runs as README.md's CI examples make them, checked for what the examples promise.
#
#   sharded_runs.sh CASE VKPHONG SOURCE_DIR WORK_DIR [SLURM_STATE_FILE]
#
#   in_step        README's Kubernetes, Slurm and GitHub Actions examples render one job file in
#                  the same 4 shards and diff the 4 shard folders where they are (no copying)
#   resume         no scheduler: SIGTERM mid-batch exits 143 after the frame being drawn;
#                  `batch --resume` then draws only the missing outputs, keeps the files that are
#                  there (same inode) and ends with the bytes of an uninterrupted run
#   slurm_example  README's Slurm example as written, on the local cluster (tools/local-slurm.sh):
#                  4 tasks whose union is byte for byte one unsharded batch, each output once, the
#                  diff job started after every task ended and passed, JUnit and report written
#   slurm_failing  the same with a missing model in the last shard: that task fails (exit 2) and
#                  the diff job never runs
#   slurm_preempt  one task of the example stopped by `scancel --signal=TERM` exits 143; requeued,
#                  it ends with the bytes of an uninterrupted run, keeping the files it had written
#
# The job files are tests/data/batch/jobs.json (the golden batch) and preempt.json. Prints
# "PASS: CASE" at the end; anything else is a failure with one line saying what.
set -euo pipefail
[[ $# -ge 4 ]] || { echo "usage: $0 CASE VKPHONG SOURCE_DIR WORK_DIR [SLURM_STATE_FILE]" >&2; exit 2; }
case_name=$1
vkphong=$2
source_dir=$3
work=$4
state_file=${5:-}

fail() {
  echo "FAIL: $case_name: $*" >&2
  exit 1
}

readme=$source_dir/README.md
batch_data=$source_dir/tests/data/batch

# The indented block that follows the paragraph starting with $1 in README.md, unindented.
readme_block() {
  awk -v start="$1" '
    index($0, start) == 1 { found = 1; next }
    found && /^    / { started = 1; print substr($0, 5); next }
    found && started && /^$/ { print ""; next }
    found && started { exit }
  ' "$readme"
}

# A work folder laid out as the job file expects: jobs.json beside ../golden_models and
# ../environments.
prepare_work() {
  local job_file=$1
  rm -rf "$work"
  mkdir -p "$work/run"
  ln -s "$source_dir/tests/data/golden_models" "$work/golden_models"
  ln -s "$source_dir/tests/data/environments" "$work/environments"
  cp "$job_file" "$work/run/jobs.json"
  cp "$batch_data/shiny.scene.json" "$work/run/"
  export PATH="$(dirname "$(readlink -f "$vkphong")"):$PATH"
  export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-$work/xdg}
  mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
  cd "$work/run"
}

# README's Slurm example: the batch script (up to the first blank line) and the submit commands.
write_slurm_example() {
  local block
  block=$(readme_block '**Slurm job array**')
  [[ -n $block ]] || fail "README.md has no Slurm job array example"
  awk '/^$/ { exit } { print }' <<<"$block" >render.sbatch
  awk 'seen { print } /^$/ { seen = 1 }' <<<"$block" >submit.sh
  grep -q 'sbatch --parsable render.sbatch' submit.sh || fail "the example does not submit render.sbatch"
}

# The same relative file list in two folders, and the same bytes in each file.
same_tree() {
  local a=$1 b=$2 file
  diff <(cd "$a" && find . -type f -name '*.png' | sort) <(cd "$b" && find . -type f -name '*.png' | sort) >&2 ||
    fail "$a and $b hold different files"
  while read -r file; do
    cmp -s "$a/$file" "$b/$file" || fail "$a/$file and $b/$file differ"
  done < <(cd "$a" && find . -type f -name '*.png')
}

# "inode path" of every file under $1, sorted by path.
inodes() {
  (cd "$1" && find . -type f -printf '%i %p\n' | sort -k2)
}

slurm_ready() {
  [[ -n $state_file && -f $state_file ]] || fail "no local Slurm (tools/local-slurm.sh start did not run or failed)"
  # shellcheck disable=SC1090
  . "$state_file"
}

# ArrayTaskId, JobState, ExitCode, StartTime, EndTime and Reason of each record of job $1, one
# line each ("-" for a field the record does not have).
job_records() {
  scontrol -o show job "$1" | awk '{
    delete f
    for (i = 1; i <= NF; ++i) { split($i, kv, "="); f[kv[1]] = substr($i, length(kv[1]) + 2) }
    n = split("ArrayTaskId JobState ExitCode StartTime EndTime Reason", keys, " ")
    line = ""
    for (k = 1; k <= n; ++k) line = line (k > 1 ? " " : "") (f[keys[k]] == "" ? "-" : f[keys[k]])
    print line
  }'
}

# Waits until job $1 has $2 records and none is pending or running. A job waiting on a dependency
# that can never be met counts as ended.
wait_ended() {
  local records
  while :; do
    records=$(job_records "$1")
    if [[ $(wc -l <<<"$records") -eq $2 ]] &&
      ! awk '$2 ~ /^(PENDING|RUNNING|CONFIGURING|COMPLETING|REQUEUED|RESIZING|SUSPENDED)$/ &&
             $6 != "DependencyNeverSatisfied" { busy = 1 } END { exit !busy }' <<<"$records"; then
      echo "$records"
      return
    fi
    sleep 0.2
  done
}

# preempt.json's job 1 writes gate.png, which the preemption cases make a FIFO with no reader:
# vkphong waits there, watching for a signal, so the stop lands at the same place however long
# the signal takes to arrive. It is taken away before the run that resumes.
STOPPED_AT_GATE='^error: stopped by SIGTERM (after 3 of 3 frames|while waiting for a reader of [^ ]*gate\.png)$'

case $case_name in
in_step)
  k8s=$(readme_block '**Kubernetes Indexed Job**')
  slurm=$(readme_block '**Slurm job array**')
  actions=$(readme_block '**GitHub Actions matrix**')
  grep -q 'completions: 4' <<<"$k8s" && grep -q 'VKPHONG_SHARD_COUNT, value: "4"' <<<"$k8s" ||
    fail "the Kubernetes example does not run 4 shards"
  grep -q -- '--array=0-3' <<<"$slurm" || fail "the Slurm example does not run 4 tasks"
  grep -q 'shard: \[0, 1, 2, 3\]' <<<"$actions" && grep -q -- '--shard ${{ matrix.shard }}/4' <<<"$actions" ||
    fail "the GitHub Actions example does not run 4 shards"
  for example in k8s slurm actions; do
    text=${!example}
    grep -q 'vkphong batch [^ ]*jobs\.json' <<<"$text" || fail "the $example example does not render jobs.json"
    grep -Eq 'vkphong diff [^ ]*goldens ([^ ]*shard[^ ]*[0-3] ){4}--junit' <<<"$text" ||
      fail "the $example example does not diff its 4 shard folders"
    if grep -Eq 'cp -r|merge-multiple' <<<"$text"; then
      fail "the $example example copies the shards together"
    fi
  done
  ;;
resume)
  prepare_work "$batch_data/preempt.json"
  vkphong batch jobs.json --quiet --output-dir reference >/dev/null
  mkdir -p out
  mkfifo out/gate.png
  vkphong batch jobs.json --quiet --resume --output-dir out >stdout.txt 2>stderr.txt &
  pid=$!
  while [[ ! -e out/a/f_02.png ]]; do
    kill -0 "$pid" 2>/dev/null || fail "batch ended before its first job was done: $(cat stderr.txt)"
    sleep 0.05
  done
  kill -TERM "$pid"
  code=0
  wait "$pid" || code=$?
  [[ $code == 143 ]] || fail "SIGTERM: exit code $code, expected 143"
  [[ $(cat stderr.txt) =~ $STOPPED_AT_GATE ]] || fail "SIGTERM: stderr is '$(cat stderr.txt)'"
  [[ ! -e out/b ]] || fail "SIGTERM: job 2 started after the stop"
  if find out -name '*.tmp-*' | grep -q .; then fail "SIGTERM left a temporary file"; fi
  before=$(inodes out)
  rm out/gate.png
  vkphong batch jobs.json --resume --output-dir out >stdout.txt
  grep -q '^job 0: ok .* (kept 3 of 3 frames)$' stdout.txt || fail "--resume did not keep job 0's frames: $(cat stdout.txt)"
  grep -q '^job 2: ok ' stdout.txt || fail "--resume did not finish job 2"
  while read -r inode path; do
    grep -qx "$inode $path" <(inodes out) || fail "--resume wrote $path again"
  done <<<"$before"
  same_tree reference out
  ;;
slurm_example | slurm_failing)
  slurm_ready
  if [[ $case_name == slurm_example ]]; then
    prepare_work "$batch_data/jobs.json"
  else
    # Job 6 (of 9) is in the last of 4 shards.
    sed 's|"../golden_models/double_sided.gltf"|"../golden_models/no_such_model.gltf"|' "$batch_data/jobs.json" >failing.json
    grep -q no_such_model failing.json || fail "the failing job file was not made"
    prepare_work "$PWD/failing.json"
  fi
  vkphong batch "$batch_data/jobs.json" --quiet --output-dir goldens >/dev/null
  write_slurm_example
  # shellcheck disable=SC1091
  . ./submit.sh
  [[ -n ${array:-} && -n ${merge:-} ]] || fail "the example's submit commands did not give both job ids"
  tasks=$(wait_ended "$array" 4)
  merged=$(wait_ended "$merge" 1)
  echo "array $array:"$'\n'"$tasks"$'\n'"merge $merge: $merged"
  if [[ $case_name == slurm_failing ]]; then
    [[ $(awk '$1 == 3 { print $2, $3 }' <<<"$tasks") == "FAILED 2:0" ]] || fail "task 3 did not fail with exit 2"
    [[ $(awk '$1 != 3 && $2 == "COMPLETED" && $3 == "0:0"' <<<"$tasks" | wc -l) == 3 ]] ||
      fail "tasks 0 to 2 did not all succeed"
    read -r _ state _ start _ reason <<<"$merged"
    [[ $state == PENDING && $reason == DependencyNeverSatisfied && $start == Unknown ]] ||
      fail "the diff job is $state ($reason), expected never to start"
    scancel "$merge"
    [[ ! -e results.xml && ! -e report.html ]] || fail "the diff job wrote its results"
    grep -q 'no_such_model.gltf' slurm-"${array}"_3.out || fail "task 3's log does not name the missing model"
  else
    [[ $(awk '$2 == "COMPLETED" && $3 == "0:0"' <<<"$tasks" | wc -l) == 4 ]] || fail "not every task succeeded"
    read -r _ state code start _ _ <<<"$merged"
    [[ $state == COMPLETED && $code == 0:0 ]] || fail "the diff job is $state with exit $code"
    last_end=$(awk '{ print $5 }' <<<"$tasks" | sort | tail -n 1)
    [[ ! $start < $last_end ]] || fail "the diff job started at $start, before the last task ended at $last_end"
    # Each output once: no relative path in two shards, and the union is the unsharded run.
    duplicates=$(for s in shards/*/; do (cd "$s" && find . -type f); done | sort | uniq -d)
    [[ -z $duplicates ]] || fail "written by two shards: $duplicates"
    [[ $(ls shards) == $'0\n1\n2\n3' ]] || fail "shard folders: $(ls shards | tr '\n' ' ')"
    mkdir union
    for s in shards/*/; do cp -r "$s". union/; done
    same_tree goldens union
    grep -q '<testsuites tests="11" failures="0" errors="0"' results.xml || fail "results.xml: $(head -c 300 results.xml)"
    [[ -s report.html && -d report_files ]] || fail "no HTML report"
    cat slurm-"$merge".out
  fi
  ;;
slurm_preempt)
  slurm_ready
  prepare_work "$batch_data/preempt.json"
  vkphong batch jobs.json --quiet --output-dir reference >/dev/null
  write_slurm_example
  mkdir -p shards/0
  mkfifo shards/0/gate.png
  job=$(sbatch --parsable --array=0 render.sbatch)
  while [[ ! -e shards/0/a/f_02.png ]]; do
    [[ $(job_records "$job" | awk '{ print $2 }') =~ ^(PENDING|RUNNING|CONFIGURING)$ ]] ||
      fail "task ended before its first job was done: $(job_records "$job")"
    sleep 0.05
  done
  scancel --full --signal=TERM "${job}_0"
  stopped=$(wait_ended "$job" 1)
  read -r _ state code _ _ _ <<<"$stopped"
  [[ $state == FAILED && $code == 143:0 ]] || fail "the signalled task is $state with exit $code, expected 143"
  grep -Eq "$STOPPED_AT_GATE" slurm-"${job}"_0.out || fail "the task's log: $(cat slurm-"${job}"_0.out)"
  [[ ! -e shards/0/b ]] || fail "job 2 started after the stop"
  before=$(inodes shards/0)
  rm shards/0/gate.png
  scontrol requeue "${job}_0"
  # A requeued job waits for its begin time; let it start now.
  scontrol update JobId="${job}_0" StartTime=now || true
  requeued=$(wait_ended "$job" 1)
  read -r _ state code _ _ _ <<<"$requeued"
  [[ $state == COMPLETED && $code == 0:0 ]] || fail "the requeued task is $state with exit $code"
  grep -q '^job 0: ok .* (kept 3 of 3 frames)$' slurm-"${job}"_0.out || fail "the requeued task did not keep job 0's frames"
  while read -r inode path; do
    grep -qx "$inode $path" <(inodes shards/0) || fail "the requeued task wrote $path again"
  done <<<"$before"
  same_tree reference shards/0
  ;;
*)
  fail "unknown case"
  ;;
esac
echo "PASS: $case_name"
