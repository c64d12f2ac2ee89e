#!/usr/bin/env python3
"""`vkphong render -o -`: the raw RGBA stream on stdout must be the frames' pixels, in
order, exactly as the PNG frames of the same command hold them.

usage: raw_stream_check.py VKPHONG WORK_DIR -- RENDER_ARGS..."""
import subprocess
import sys
from pathlib import Path

import png_pixels


def main():
    vkphong, work = sys.argv[1], Path(sys.argv[2])
    args = sys.argv[sys.argv.index("--") + 1:]
    frames = int(args[args.index("--frames") + 1])
    work.mkdir(parents=True, exist_ok=True)
    stream = subprocess.run([vkphong, "render", *args, "-o", "-"], capture_output=True)
    if stream.returncode != 0:
        sys.exit(f"FAIL: render -o - exited {stream.returncode}: {stream.stderr.decode()}")
    files = subprocess.run([vkphong, "render", *args, "-o", str(work / "frame_%d.png")], capture_output=True)
    if files.returncode != 0:
        sys.exit(f"FAIL: render to PNG files exited {files.returncode}: {files.stderr.decode()}")
    expected = bytearray()
    for i in range(frames):
        width, height, channels, pixels = png_pixels.decode(work / f"frame_{i}.png")
        if channels != 4:
            sys.exit(f"FAIL: frame_{i}.png is not RGBA")
        expected += pixels
    if len(stream.stdout) != frames * width * height * 4:
        sys.exit(f"FAIL: the stream has {len(stream.stdout)} bytes, not {frames} x {width}x{height}x4")
    if stream.stdout != bytes(expected):
        first = next(i for i in range(len(expected)) if stream.stdout[i] != expected[i])
        sys.exit(f"FAIL: the stream differs from the PNG frames first at byte {first}")
    if stream.stderr:
        sys.exit(f"FAIL: unexpected stderr: {stream.stderr.decode()}")
    print(f"PASS: {frames} frames of {width}x{height} RGBA equal the PNG frames")


if __name__ == "__main__":
    main()
