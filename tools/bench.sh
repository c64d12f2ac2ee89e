#!/usr/bin/env bash
# Runs the benchmark matrix and prints a markdown table: the default scene, DamagedHelmet and a
# generated stress scene (about 1M triangles, 16 point lights), at 1280x720 and 1920x1080,
# headless and windowed (under Xvfb when there is no display).
#
#   tools/bench.sh [BUILD_DIR [OTHER_BUILD_DIR]]
#
# With two build folders every case runs alternately in both (A, B, A, B, ...), so that drift on
# a shared machine hits both alike; each figure is the median over the runs.
# BENCH_RUNS (default 3) runs per case and build, BENCH_FRAMES (default 100) frames per run
# (BENCH_STRESS_FRAMES, default 5, for the stress scene, whose frames take most of a second).
# Unless GLIBC_TUNABLES is set already, every run gets GLIBC_TUNABLES=glibc.malloc.hugetlb=1, the
# heap opt-in of docs/command-line.md (BENCHMARKS.md, Start-up: heap pages): the figures are the
# renderer's, not the page faults'. Set GLIBC_TUNABLES= (empty) to measure the default heap.
# DamagedHelmet comes from the test corpus (VKPHONG_CORPUS_DIR, default ../shared/corpus); without
# it the helmet rows are left out with a note on stderr.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
builds=("${1:-$root/build}")
[[ $# -ge 2 ]] && builds+=("$2")
runs=${BENCH_RUNS:-3}
frames=${BENCH_FRAMES:-100}
stress_frames=${BENCH_STRESS_FRAMES:-5}
export GLIBC_TUNABLES=${GLIBC_TUNABLES-glibc.malloc.hugetlb=1}
if [[ -z "${XDG_RUNTIME_DIR:-}" ]]; then
  export XDG_RUNTIME_DIR="/tmp/vkphong-runtime-$(id -u)"
  mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
fi

stress="${builds[0]}/stress"
[[ -f "$stress/stress.gltf" ]] || python3 "$root/tools/make_stress_scene.py" "$stress" >&2
helmet="${VKPHONG_CORPUS_DIR-$root/../shared/corpus}/valid/gdlynx_DamagedHelmet_gltf/DamagedHelmet.gltf"
declare -A scenes=([default]="" [helmet]="$helmet" [stress]="--scene $stress/stress.json")
scene_names=(default helmet stress)
if [[ ! -f $helmet ]]; then
  echo "note: $helmet not found (no test corpus), so the helmet rows are left out" >&2
  scene_names=(default stress)
fi
display=()
[[ -n "${DISPLAY:-}" ]] || display=(xvfb-run -a)

# Median of the numbers on stdin.
median() { sort -g | awk '{ v[NR] = $1 } END { if (NR) print v[int((NR + 1) / 2)]; else print "-" }'; }
# One field of the bench JSON, by a Python expression on `d`.
field() { python3 -c "import json,sys; d=json.load(sys.stdin); print(round($1, 2))"; }

echo "| scene | size | mode | build | triangles | frame median ms | frame p95 ms | GPU median ms | first frame ms | load ms | upload ms | peak RSS MiB |"
echo "|---|---|---|---|---|---|---|---|---|---|---|---|"
for scene in "${scene_names[@]}"; do
  for size in 1280x720 1920x1080; do
    for mode in headless window; do
      declare -A results=()
      for ((run = 0; run < runs; run++)); do
        for b in "${!builds[@]}"; do
          n=$frames warm=10
          [[ $scene == stress ]] && n=$stress_frames warm=1
          command=("${builds[$b]}/vkphong" bench ${scenes[$scene]} --size "$size" --bench-frames "$n" --warmup "$warm")
          [[ $mode == window ]] && command=("${display[@]}" "${command[@]}" --window)
          results[$b]+="$("${command[@]}" 2>/dev/null | tr -d '\n')"$'\n'
        done
      done
      for b in "${!builds[@]}"; do
        col() { printf '%s' "${results[$b]}" | while read -r json; do field "$1" <<<"$json"; done | median; }
        gpu=$(col 'd["frame_ms"]["gpu"]["median"] if d["frame_ms"].get("gpu") else -1')
        first='-'; upload='-'
        [[ $mode == headless ]] && first=$(col 'd["first_frame_ms"]') && upload=$(col 'd["upload_ms"]')
        echo "| $scene | $size | $mode | $(basename "${builds[$b]}") | $(col 'd["triangles"]') |" \
             "$(col 'd["frame_ms"]["wall"]["median"]') | $(col 'd["frame_ms"]["wall"]["p95"]') | $gpu |" \
             "$first | $(col 'd["load_ms"]["total"]') | $upload | $(col 'd["peak_rss_mib"]') |"
      done
    done
  done
done
