#!/usr/bin/env python3
"""Writes the tiny PNGs the `vkphong diff` tests compare (run once; the outputs are committed).

The encoder here is deliberately not vkphong's (filter None, RGB and RGBA colour types), so the
tests show that diff compares decoded pixels, not file bytes."""
import math
import struct
import zlib
from pathlib import Path

HERE = Path(__file__).resolve().parent
WIDTH, HEIGHT = 16, 12


def png(width, height, pixels, alpha=True):
    channels = 4 if alpha else 3
    raw = b"".join(
        b"\x00" + bytes(v for p in pixels[y * width:(y + 1) * width] for v in p[:channels])
        for y in range(height))

    def chunk(kind, data):
        return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))

    header = struct.pack(">IIBBBBB", width, height, 8, 6 if alpha else 2, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", zlib.compress(raw, 9)) +
            chunk(b"IEND", b""))


def gradient(width, height):
    return [[x * 255 // (width - 1), y * 255 // (height - 1), (x + y) * 8 % 256, 255]
            for y in range(height) for x in range(width)]


def main():
    reference = gradient(WIDTH, HEIGHT)
    (HERE / "reference.png").write_bytes(png(WIDTH, HEIGHT, reference))
    (HERE / "reference_rgb.png").write_bytes(png(WIDTH, HEIGHT, reference, alpha=False))

    off_by_one = [list(p) for p in reference]
    off_by_one[4 * WIDTH + 3][1] += 1 if off_by_one[4 * WIDTH + 3][1] < 255 else -1
    (HERE / "off_by_one.png").write_bytes(png(WIDTH, HEIGHT, off_by_one))

    off_by_ten = [list(p) for p in reference]
    for i in (0, 17, 50, 191):  # four pixels, red channel
        off_by_ten[i][0] = off_by_ten[i][0] + 10 if off_by_ten[i][0] < 128 else off_by_ten[i][0] - 10
    (HERE / "off_by_ten.png").write_bytes(png(WIDTH, HEIGHT, off_by_ten))

    # What `diff --heatmap` must draw for reference vs off_by_ten: black, except the four pixels,
    # whose difference 10 sits at log(10) / log(255) of the blue-green-yellow-red ramp.
    position = 3 * math.log(10) / math.log(255)  # 1.246: between green and yellow
    hot = [round((position - 1) * 255), 255, 0, 255]
    heatmap = [hot if i in (0, 17, 50, 191) else [0, 0, 0, 255] for i in range(WIDTH * HEIGHT)]
    (HERE / "heatmap_off_by_ten.png").write_bytes(png(WIDTH, HEIGHT, heatmap))

    (HERE / "wider.png").write_bytes(png(WIDTH + 4, HEIGHT, gradient(WIDTH + 4, HEIGHT)))
    (HERE / "not_a_png.png").write_bytes(b"this is not a PNG\n")
    whole = png(WIDTH, HEIGHT, reference)
    (HERE / "truncated.png").write_bytes(whole[:len(whole) // 2])


if __name__ == "__main__":
    main()
