#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, build-fuzz/) and runs one of them.
#
#   tools/fuzz.sh TARGET[:SEEDS] SECONDS [LIBFUZZER_ARGS...]   fuzz TARGET for SECONDS from its seeds
#   tools/fuzz.sh check TARGET[:SEEDS] RUNS [LIBFUZZER_ARGS...] RUNS inputs, fixed seed, fresh corpus
#   tools/fuzz.sh minimize TARGET CRASH_FILE                   minimise a crasher into tests/fuzz-regressions/
#   tools/fuzz.sh build                                        only build
#
# Exploring (the first form) finds new inputs by chance: it runs for a time, from a random seed,
# adding to a corpus kept between runs. `check` is the test suite's gate and explores the same
# inputs on every machine and every run: libFuzzer's -seed=1, a fixed number of inputs rather than a
# time, a corpus folder emptied first and never reloaded (-reload=0: the reload is timed), and no
# address-space randomisation (setarch -R), since the comparisons libFuzzer learns from can hold
# addresses. It fails when the code changed, never by the luck of the draw or the machine's speed.
#
# TARGET is one of gltf_glb, gltf_json, scene_file, png, obj, texture, output_pattern, folder_diff,
# batch_file, hdr. Seeds are read where they live (the test
# corpus when there is one: VKPHONG_CORPUS_DIR, default ../shared/corpus; the project's test data and
# assets). :SEEDS picks another seed set for the same target, for compressed glTF, whose decoders
# plain seeds seldom reach: gltf_glb:draco, gltf_glb:meshopt and gltf_glb:webp start from the files
# of corpus-ext/compressed (VKPHONG_CORPUS_EXT_DIR, default the corpus's ../corpus-ext) named
# *_draco.glb, *_meshopt*.glb and *_webp.glb; draco adds the corpus's .glb files that use
# KHR_draco_mesh_compression, and without corpus-ext starts from those alone. A set without seed
# files says so and exits 0. libFuzzer truncates seeds to -max_len, so give one as large as the
# seeds worth keeping (tests/cmake/fuzz.cmake does). Inputs that add coverage accumulate in
# build-fuzz/corpus/TARGET[-SEEDS] and crashers land in build-fuzz/artifacts/TARGET[-SEEDS]/.
# Extra arguments go to libFuzzer, e.g. -jobs=2 -workers=2 or -max_len=100000. VKPHONG_FUZZ_BUILD
# picks another build folder; VKPHONG_FUZZ_NO_BUILD=1 runs what is there without building;
# VKPHONG_WERROR=ON treats warnings as errors (tools/test.sh sets it).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
build=${VKPHONG_FUZZ_BUILD:-$root/build-fuzz}
corpus=${VKPHONG_CORPUS_DIR-$root/../shared/corpus}
corpus_ext=${VKPHONG_CORPUS_EXT_DIR-${corpus:+$corpus/../corpus-ext}}

usage() {
    sed -n '4,8p' "$0" >&2
    exit 2
}

build_fuzzers() {
    # CTest's bounded runs (tests/cmake/fuzz.cmake) run inside a tree that is already built.
    if [[ -n ${VKPHONG_FUZZ_NO_BUILD:-} ]]; then
        return
    fi
    # RelWithDebInfo: optimised like the release build (the code paths fuzzed are the shipped
    # ones) and with line numbers in the stacks. -Werror only when asked: clang warns where GCC,
    # the project's compiler, does not, and outside CI a warning must not stop a fuzzing session.
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
        -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_CXX_FLAGS=-fsanitize=fuzzer-no-link \
        -DVKPHONG_SANITIZE=ON -DVKPHONG_WERROR="${VKPHONG_WERROR:-OFF}" -DVKPHONG_FUZZ=ON >/dev/null
    cmake --build "$build" --target fuzz_gltf_glb fuzz_gltf_json fuzz_scene_file fuzz_png fuzz_obj fuzz_texture \
        fuzz_output_pattern fuzz_folder_diff fuzz_batch_file fuzz_hdr
}

# The corpus files named like $1, none when there is no corpus.
corpus_files() {
    if [[ -n $corpus && -d $corpus ]]; then
        find "$corpus" -name "$1"
    fi
}

# The files of corpus-ext/compressed named like $1, none without corpus-ext.
compressed_files() {
    if [[ -n $corpus_ext && -d $corpus_ext/compressed ]]; then
        find "$corpus_ext/compressed" -name "$1"
    fi
}

# The seed files of a target (or TARGET:SEEDS), one per line. Without a corpus the .glb target
# starts from the project's own .glb regressions.
seeds() {
    case $1 in
    gltf_glb) corpus_files '*.glb' | grep . || find "$root/tests/fuzz-regressions/gltf_glb" -name '*.glb' ;;
    gltf_glb:draco)
        compressed_files '*_draco.glb'
        corpus_files '*.glb' | xargs -r grep -l KHR_draco_mesh_compression || true
        ;;
    gltf_glb:meshopt) compressed_files '*_meshopt*.glb' ;;
    gltf_glb:webp) compressed_files '*_webp.glb' ;;
    gltf_json) corpus_files '*.gltf' && find "$root/assets/default_scene" "$root/tests/data/animation" "$root/tests/data/skins" -name '*.gltf' ;;
    scene_file) ls "$root"/tests/data/scenes_bad/*.json "$root/assets/default_scene/default_scene.json" ;;
    png) ls "$root"/tests/data/diff/*.png "$root"/assets/default_scene/*.png ;;
    obj) ls "$root"/tests/data/obj_models/*.fuzz ;;
    texture) ls "$root"/assets/default_scene/*.png && corpus_files '*.jpg' ;;
    output_pattern | folder_diff) ls "$root/tests/fuzz-regressions/$1"/* ;;
    batch_file) ls "$root"/tests/data/batch/*.json ;;
    hdr) ls "$root"/tests/data/environments/*.hdr ;;
    *) echo "unknown target '$1' (gltf_glb[:draco|:meshopt|:webp], gltf_json, scene_file, png, obj, texture, output_pattern, folder_diff, batch_file, hdr)" >&2 && exit 2 ;;
    esac
}

# The JSON targets share a dictionary of glTF and scene-file keys: mutations that splice in whole
# keys reach the checks behind them far sooner than byte flips.
dictionary() {
    case ${1%%:*} in
    gltf_glb | gltf_json) echo "-dict=$root/fuzz/gltf.dict" ;;
    scene_file | batch_file) echo "-dict=$root/fuzz/scene.dict" ;;
    obj) echo "-dict=$root/fuzz/obj.dict" ;;
    esac
}

# fuzz TARGET[:SEEDS] CORPUS_DIR LIBFUZZER_ARGS...: builds, then runs the target from its seeds,
# keeping the inputs that add coverage in CORPUS_DIR; with no_aslr set, without address-space
# randomisation.
fuzz() {
    local target=$1 corpus_dir=$2
    shift 2
    local list
    list=$(seeds "$target" | paste -sd, -)
    if [[ -z $list ]]; then
        echo "fuzz.sh: no seed files for $target (corpus-ext: '$corpus_ext'); nothing fuzzed"
        exit 0
    fi
    build_fuzzers
    local run=${target/:/-}
    mkdir -p "$corpus_dir" "$build/artifacts/$run"
    # The seeds are read in place (-seed_inputs), never copied; rss_limit stays at libFuzzer's
    # 2 GB so that an input the loader lets allocate without bound shows up as a finding.
    local launch=()
    if [[ -n ${no_aslr:-} ]]; then
        # A sandbox may forbid the personality flag; the run is then as deterministic as ASLR allows.
        if setarch "$(uname -m)" -R true 2>/dev/null; then
            launch=(setarch "$(uname -m)" -R)
        else
            echo "fuzz.sh: setarch -R is not permitted here; running with address randomisation" >&2
        fi
    fi
    "${launch[@]}" "$build/fuzz/fuzz_${target%%:*}" "$corpus_dir" -seed_inputs="$list" \
        -artifact_prefix="$build/artifacts/$run/" -print_final_stats=1 $(dictionary "$target") "$@"
}

case ${1:-} in
build)
    build_fuzzers
    ;;
minimize)
    [[ $# -eq 3 ]] || usage
    seeds "$2" >/dev/null
    build_fuzzers
    out=$root/tests/fuzz-regressions/$2
    mkdir -p "$out"
    name=$(basename "$3")
    # -minimize_crash keeps shrinking while the input still crashes; 60 s is plenty for inputs of
    # a few kB, and whatever it has at the end is still a crasher.
    "$build/fuzz/fuzz_$2" -minimize_crash=1 -max_total_time=60 -exact_artifact_path="$out/$name" "$3" || true
    echo "minimised crasher: $out/$name"
    ;;
"" | -h | --help)
    usage
    ;;
check)
    [[ $# -ge 3 ]] || usage
    target=$2
    runs=$3
    shift 3
    run=${target/:/-}
    rm -rf "$build/check-corpus/$run"
    no_aslr=1 fuzz "$target" "$build/check-corpus/$run" -runs="$runs" -seed=1 -reload=0 "$@"
    ;;
*)
    [[ $# -ge 2 ]] || usage
    target=$1
    seconds=$2
    shift 2
    fuzz "$target" "$build/corpus/${target/:/-}" -max_total_time="$seconds" "$@"
    ;;
esac
