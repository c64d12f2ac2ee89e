#!/usr/bin/env python3
"""Renders every golden case (tests/scenes/NAME.json) on another Vulkan driver than the goldens'
(lavapipe) and measures each against the golden it is checked with: the largest channel
difference, the share of pixels more than 8 levels off, PSNR and SSIM. Prints the table that
docs/drivers.md keeps; heatmaps and renders stay in BUILD/cross-driver/ to be looked at.

  tools/cross_driver.py [-B BUILD] [--icd ICD_JSON] [--write] [NAME...]

--icd names the driver's ICD file (default SwiftShader's, from Debian's chromium package), given
to the loader as VK_ICD_FILENAMES. --write stores each match case's bound in its descriptor as
"cross_driver_bad_share": 1.5 times the measured share, rounded up to a multiple of 0.0005
(0.05 %), so the check holds what was measured with a margin for another build of the driver and
catches what the same-driver negative cases catch (1.3 % and more)."""
import argparse
import json
import math
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
STEP = 0.0005


def bound(share):
    return max(STEP, math.ceil(share * 1.5 / STEP - 1e-9) * STEP)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-B", dest="build", default=str(ROOT / "build"))
    parser.add_argument("--icd", default="/usr/lib/chromium/vk_swiftshader_icd.json")
    parser.add_argument("--write", action="store_true")
    parser.add_argument("names", nargs="*")
    args = parser.parse_args()
    build = pathlib.Path(args.build).resolve()
    exe = build / "vkphong"
    work = build / "cross-driver"
    work.mkdir(parents=True, exist_ok=True)
    env = dict(os.environ, VK_ICD_FILENAMES=args.icd)
    if "XDG_RUNTIME_DIR" not in env:
        env["XDG_RUNTIME_DIR"] = str(work / "xdg")
        os.makedirs(env["XDG_RUNTIME_DIR"], mode=0o700, exist_ok=True)
    corpus = (ROOT / ".." / "shared" / "corpus").resolve()
    names = args.names or sorted(p.stem for p in (ROOT / "tests" / "scenes").glob("*.json"))
    print("| case | max channel | bad pixels (> 8) | PSNR (dB) | SSIM | bound |")
    print("|------|-------------|------------------|-----------|------|-------|")
    for name in names:
        descriptor = ROOT / "tests" / "scenes" / f"{name}.json"
        case = json.loads(descriptor.read_text())
        if case.get("expect") == "differ":
            continue  # checked with the same-driver thresholds, which they must exceed
        if str(case.get("model", "")).startswith("../shared/corpus/") and not corpus.is_dir():
            continue
        actual = work / f"{name}.png"
        subprocess.run(["cmake", f"-DVKPHONG_EXE={exe}", f"-DSOURCE_DIR={ROOT}", f"-DCORPUS_DIR={corpus}",
                        f"-DDESCRIPTOR={descriptor}", f"-DWORK_DIR={work}", "-DMODE=render", f"-DACTUAL={actual}",
                        "-P", str(ROOT / "tests" / "tools" / "golden_check.cmake")],
                       env=env, check=True, stdout=subprocess.DEVNULL)
        golden = ROOT / "tests" / "golden" / f"{case.get('compare_with', name)}.png"
        result = subprocess.run([str(exe), "diff", str(actual), str(golden), "--threshold", "8", "--json",
                                 "--heatmap", str(work / f"{name}.heatmap.png")],
                                env=env, capture_output=True, text=True)
        if result.returncode not in (0, 1):
            sys.exit(f"{name}: diff failed: {result.stderr.strip()}")
        m = json.loads(result.stdout)
        psnr = "inf" if m["psnr_db"] is None else f"{m['psnr_db']:.1f}"
        limit = bound(m["bad_share"])
        print(f"| {name} | {m['max_channel_diff']} | {m['bad_pixels']} ({100 * m['bad_share']:.3f} %) | {psnr} | "
              f"{m['ssim']:.4f} | {100 * limit:.2f} % |")
        if args.write:
            case["cross_driver_bad_share"] = round(limit, 4)
            descriptor.write_text(json.dumps(case) + "\n")


if __name__ == "__main__":
    main()
