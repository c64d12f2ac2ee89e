#!/bin/sh
# The batch figures of BENCHMARKS.md: 50 jobs in one `vkphong batch` against 50 `vkphong render`
# processes (wall time, peak RSS, identical outputs); a 200-frame sequence in one run against 4
# shards run at once; a folder diff of 500 pairs of 1280x720 images with JUnit and the HTML report.
#
#   tools/bench_batch.sh BUILD_DIR HELMET.glb WORK_DIR
set -eu
V=$(realpath "$1")/vkphong
HELMET=$(realpath "$2")
WORK=$3
mkdir -p "$WORK" && cd "$WORK" && rm -rf b r s d && mkdir -p b r s/all s/0 s/1 s/2 s/3 d/src d/exp d/act
: > times.txt

# 50 jobs: 25 of the built-in scene, then 25 of the helmet; sizes 320x180, 640x360, 1280x720 in turn.
python3 - "$HELMET" <<'PY'
import json, sys
sizes = ["320x180", "640x360", "1280x720"]
jobs, renders = [], []
for i in range(50):
    job = {"output": f"j{i:02d}.png", "size": sizes[i % 3], "time": i * 0.25}
    args = ["--size", sizes[i % 3], "--time", str(i * 0.25)]
    if i >= 25:
        job["model"] = sys.argv[1]
        args = [sys.argv[1]] + args
    jobs.append(job)
    renders.append(" ".join(args) + f" -o r/j{i:02d}.png")
json.dump({"version": 1, "jobs": jobs}, open("jobs50.json", "w"), indent=1)
open("renders50.txt", "w").write("\n".join(renders) + "\n")
PY
/usr/bin/time -f "batch50 wall %e s maxrss %M KiB" "$V" batch jobs50.json --quiet --output-dir b > batch.out 2>> times.txt
start=$(date +%s.%N); : > rss.txt
while read -r line; do /usr/bin/time -f "%M" -a -o rss.txt "$V" render $line > /dev/null 2>&1; done < renders50.txt
end=$(date +%s.%N)
echo "renders50 wall $(echo "$end - $start" | bc) s largest maxrss $(sort -n rss.txt | tail -1) KiB" >> times.txt
same=0; for f in b/*.png; do cmp -s "$f" "r/$(basename "$f")" && same=$((same + 1)); done
echo "identical $same/50" >> times.txt

/usr/bin/time -f "frames200 unsharded wall %e s" "$V" render --frames 200 --size 640x360 -q -o s/all/f_%03d.png > /dev/null 2>> times.txt
start=$(date +%s.%N)
for i in 0 1 2 3; do "$V" render --frames 200 --size 640x360 -q --shard $i/4 -o s/$i/f_%03d.png > /dev/null & done
wait
end=$(date +%s.%N)
echo "frames200 4 shards wall $(echo "$end - $start" | bc) s" >> times.txt

# 500 pairs: 10 distinct frames 50 times each; 10 actual images are another frame.
"$V" render --frames 11 --fps 2 -q -o d/src/f_%02d.png > /dev/null
for i in $(seq 0 499); do
  n=$(printf %02d $((i % 10))); g=g$((i / 100))
  mkdir -p d/exp/$g d/act/$g
  cp d/src/f_$n.png d/exp/$g/p$i.png
  if [ $((i % 50)) -eq 7 ]; then cp d/src/f_10.png d/act/$g/p$i.png; else cp d/src/f_$n.png d/act/$g/p$i.png; fi
done
/usr/bin/time -f "diff500 wall %e s maxrss %M KiB" "$V" diff d/exp d/act --min-psnr 40 --junit d/results.xml \
  --report d/report/report.html > d/diff.out 2>> times.txt || true
tail -2 d/diff.out | head -1 >> times.txt
cat times.txt
