#!/usr/bin/env python3
"""Writes tests/data/environments/sky.hdr: a small equirectangular Radiance image (a blue sky
brightening towards the zenith, a brown ground and a small bright sun 30 degrees above +X) that
the image-based light's golden images are lit by. Standard library only.

    tools/make_test_environment.py [OUTPUT.hdr]
"""
import math
import pathlib
import sys

WIDTH, HEIGHT = 128, 64


def rgbe(r, g, b):
    m = max(r, g, b)
    if m < 1e-32:
        return bytes([0, 0, 0, 0])
    mantissa, exponent = math.frexp(m)
    scale = mantissa * 256.0 / m
    return bytes([int(r * scale), int(g * scale), int(b * scale), exponent + 128])


def radiance(x, y):
    # vkphong's mapping: the centre column looks along -Z, +X a quarter width to its right, top row +Y.
    theta = math.pi * (y + 0.5) / HEIGHT
    phi = 2.0 * math.pi * ((x + 0.5) / WIDTH - 0.5)
    d = (math.sin(theta) * math.sin(phi), math.cos(theta), -math.sin(theta) * math.cos(phi))
    sun = (math.cos(math.radians(30)), math.sin(math.radians(30)), 0.0)
    if sum(a * b for a, b in zip(d, sun)) > 0.995:
        return (40.0, 36.0, 30.0)
    if d[1] > 0.0:
        return (0.25 + 0.15 * d[1], 0.45 + 0.15 * d[1], 0.9)
    return (0.25, 0.2, 0.15)


def main():
    out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else
                       pathlib.Path(__file__).resolve().parent.parent / "tests/data/environments/sky.hdr")
    data = bytearray(b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y %d +X %d\n" % (HEIGHT, WIDTH))
    for y in range(HEIGHT):
        for x in range(WIDTH):
            data += rgbe(*radiance(x, y))
    out.write_bytes(bytes(data))


if __name__ == "__main__":
    main()
