"""Peak memory of render and batch for models of large textures inside the load limits. Two PNGs of
16384x10000 RGBA (600 KB each: zeros compress well) hold 1.22 GiB of pixels, 1.63 GiB with their
mips, under max_total_bytes (2 GiB). Checks:
  - render of a model using both peaks under 2x that limit (4 GiB);
  - batch of two jobs, each a model with one of the images, peaks within 20 % of a render of one
    of them: the first job's model is freed before the second loads.
Usage: texture_memory_check.py VKPHONG WORK_DIR"""
import base64
import json
import os
import shutil
import struct
import subprocess
import sys
import zlib

vkphong, work = os.path.abspath(sys.argv[1]), sys.argv[2]
shutil.rmtree(work, ignore_errors=True)
os.makedirs(work)
os.chdir(work)

LIMIT = 2 << 30  # max_total_bytes


def fail(message):
    print("FAIL: " + message)
    sys.exit(1)


def write_png(path, width, height):
    def chunk(kind, body):
        return struct.pack(">I", len(body)) + kind + body + struct.pack(">I", zlib.crc32(kind + body))
    z = zlib.compressobj(9)
    row = bytes(1 + 4 * width)  # filter byte 0, then transparent black
    idat = b"".join(z.compress(row) for _ in range(height)) + z.flush()
    header = struct.pack(">IIBBBBB", width, height, 8, 6, 0, 0, 0)
    with open(path, "wb") as out:
        out.write(b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", header) + chunk(b"IDAT", idat) + chunk(b"IEND", b""))


def write_model(path, images):
    """One triangle per image, each with a material whose base colour is that image."""
    data = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<6f", 0, 0, 1, 0, 0, 1)
    model = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1}, "material": i}
                                   for i in range(len(images))]}],
        "buffers": [{"byteLength": len(data),
                     "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}],
        "bufferViews": [{"buffer": 0, "byteLength": 36}, {"buffer": 0, "byteOffset": 36, "byteLength": 24}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                       "min": [0, 0, 0], "max": [1, 1, 0]},
                      {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"}],
        "images": [{"uri": image} for image in images],
        "textures": [{"source": i} for i in range(len(images))],
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": i}}} for i in range(len(images))],
    }
    with open(path, "w") as out:
        json.dump(model, out)


def peak_kib(*args):
    """Runs vkphong with args; its peak resident memory (KiB). Fails on a non-zero exit."""
    process = subprocess.Popen([vkphong, *args], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    stderr = process.stderr.read().decode(errors="replace")
    _, status, usage = os.wait4(process.pid, 0)
    process.returncode = os.waitstatus_to_exitcode(status)
    if process.returncode != 0 or stderr:
        fail(f"vkphong {' '.join(args)}: exit {process.returncode}: {stderr.strip()}")
    return usage.ru_maxrss


write_png("a.png", 16384, 10000)
shutil.copy("a.png", "b.png")
write_model("both.gltf", ["a.png", "b.png"])
write_model("a.gltf", ["a.png"])
write_model("b.gltf", ["b.png"])
with open("jobs.json", "w") as out:
    json.dump({"version": 1, "jobs": [{"model": "a.gltf", "output": "ja.png", "size": "64x64"},
                                      {"model": "b.gltf", "output": "jb.png", "size": "64x64"}]}, out)

both = peak_kib("render", "both.gltf", "--size", "64x64", "-o", "both.png")
if both * 1024 > 2 * LIMIT:
    fail(f"render of two 16384x10000 textures peaks at {both // 1024} MiB, over 2x the limit")
one = peak_kib("render", "a.gltf", "--size", "64x64", "-o", "a.png.out.png")
batch = peak_kib("batch", "-q", "jobs.json")
if batch > 1.2 * one:
    fail(f"batch of two one-texture models peaks at {batch // 1024} MiB, a render of one at {one // 1024} MiB")
print(f"PASS: render of both textures {both // 1024} MiB (bound 4096 MiB), one {one // 1024} MiB, "
      f"batch of one after the other {batch // 1024} MiB")
