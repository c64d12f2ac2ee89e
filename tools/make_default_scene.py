#!/usr/bin/env python3
"""Generate vkphong's built-in default scene: assets/default_scene/.

Writes default_scene.gltf, default_scene.bin and six procedurally generated PNG
textures (diffuse, specular-glossiness and tangent-space normal map for a wooden
crate and for a stone-tile floor). Every pixel and every byte comes from this
script: no external images, fonts or data. The output is deterministic: running
the script again gives byte-identical files (fixed seeds, no PNG metadata,
JSON written in a fixed key order, float32 data packed little-endian).

Usage:
    python3 tools/make_default_scene.py [--out DIR] [--preview PNG]

Needs numpy and PIL (Debian: python3-numpy, python3-pil).

Conventions (glTF 2.0):
  * UV origin top-left, v grows downward in the image.
  * Normal maps are tangent space, +X = image right (increasing u), +Y = image
    up (decreasing v), +Z out of the surface; stored as n * 0.5 + 0.5, linear.
    From a height field h(x, y_up): n = normalize(-dh/dx, -dh/dy_up, 1), so
    the upper side of a raised bump has green > 128 and its right side red > 128.
  * specularGlossinessTexture: RGB = specular colour (sRGB), A = glossiness
    (linear). The renderer maps glossiness g to Phong shininess with
    r = 1 - g, shininess = 2 / max(r^4, 1e-4) - 2, clamped to [1, 1024].
  * No TANGENT attributes: the loader generates them. One face of the crate
    has its U reversed (a mirrored texture), so handedness splitting matters.
"""

import os
import sys


def _reexec_with_system_python():
    """numpy/PIL come from Debian packages; a pyenv python3 first on PATH lacks them."""
    system_python = "/usr/bin/python3"
    if (os.environ.get("VKPHONG_ASSET_REEXEC") != "1" and os.path.exists(system_python)
            and os.path.realpath(sys.executable) != os.path.realpath(system_python)):
        os.environ["VKPHONG_ASSET_REEXEC"] = "1"
        os.execv(system_python, [system_python] + sys.argv)


try:
    import numpy as np
    from PIL import Image, ImageDraw
except ImportError:
    _reexec_with_system_python()
    sys.stderr.write("error: make_default_scene.py needs numpy and PIL "
                     "(apt-get install python3-numpy python3-pil)\n")
    sys.exit(2)

import argparse
import json
import math
import struct

GENERATOR = "vkphong tools/make_default_scene.py"
CRATE_SIZE = 512   # crate textures: one texture per cube face (1 x 1 unit)
FLOOR_SIZE = 512   # floor textures: one repeat covers 2 x 2 units (UV 0..5 on 10 x 10)

# ---------------------------------------------------------------------------
# Glossiness <-> Phong shininess (the renderer's mapping)
# ---------------------------------------------------------------------------


def shininess_from_gloss(g):
    r = 1.0 - g
    return min(max(2.0 / max(r ** 4, 1e-4) - 2.0, 1.0), 1024.0)


def gloss_from_shininess(s):
    return 1.0 - (2.0 / (s + 2.0)) ** 0.25


def gloss_byte(s):
    """8-bit alpha value whose glossiness gives Phong shininess ~s."""
    return int(round(gloss_from_shininess(s) * 255.0))


# Target shininess per surface (the original uses 32 everywhere).
SHININESS = {
    "steel": 96.0,      # crate frame
    "rivet": 128.0,     # rivet heads, polished by handling
    "rust": 6.0,
    "wood": 5.0,
    "paint": 8.0,
    "tile": 24.0,       # floor stone: slightly polished
    "mortar": 3.0,
}

# ---------------------------------------------------------------------------
# Small numeric functions (all deterministic, no global random state)
# ---------------------------------------------------------------------------


def smoothstep(e0, e1, x):
    t = np.clip((x - e0) / (e1 - e0), 0.0, 1.0)
    return t * t * (3.0 - 2.0 * t)


class PeriodicNoise:
    """Value noise on a periodic random lattice: noise(x, y) with period (w, h)."""

    def __init__(self, rng, w, h):
        self.w, self.h = w, h
        self.grid = rng.rand(h, w)

    def __call__(self, x, y):
        x0f = np.floor(x)
        y0f = np.floor(y)
        fx = x - x0f
        fy = y - y0f
        x0 = x0f.astype(np.int64) % self.w
        y0 = y0f.astype(np.int64) % self.h
        x1 = (x0 + 1) % self.w
        y1 = (y0 + 1) % self.h
        sx = fx * fx * fx * (fx * (fx * 6.0 - 15.0) + 10.0)
        sy = fy * fy * fy * (fy * (fy * 6.0 - 15.0) + 10.0)
        g = self.grid
        a = g[y0, x0] * (1.0 - sx) + g[y0, x1] * sx
        b = g[y1, x0] * (1.0 - sx) + g[y1, x1] * sx
        return a * (1.0 - sy) + b * sy


def fbm(rng, x, y, cells_x, cells_y, octaves=4, gain=0.5):
    """Fractal noise in [0, 1]; x, y in [0, 1) map to a whole number of cells, so it tiles."""
    total = np.zeros(np.broadcast(x, y).shape)
    amp, norm = 1.0, 0.0
    cx, cy = cells_x, cells_y
    for _ in range(octaves):
        n = PeriodicNoise(rng, cx, cy)
        total += amp * n(x * cx, y * cy)
        norm += amp
        amp *= gain
        cx *= 2
        cy *= 2
    return total / norm


def blur(a, sigma):
    """Separable Gaussian blur with wrap-around (textures tile)."""
    if sigma <= 0:
        return a
    radius = int(math.ceil(sigma * 3.0))
    offsets = range(-radius, radius + 1)
    weights = [math.exp(-0.5 * (o / sigma) ** 2) for o in offsets]
    wsum = sum(weights)
    out = np.zeros_like(a)
    for o, w in zip(offsets, weights):
        out += np.roll(a, o, axis=1) * (w / wsum)
    out2 = np.zeros_like(a)
    for o, w in zip(offsets, weights):
        out2 += np.roll(out, o, axis=0) * (w / wsum)
    return out2


def height_to_normal(h, texel_size, strength=1.0):
    """Tangent-space normals from a height field (rows = image y, downward).

    h and texel_size in the same unit. Image up is decreasing row, so
    dh/dy_up = -dh/drow and n = normalize(-dh/dx, -dh/dy_up, 1)
                             = normalize(-dh/dx, +dh/drow, 1).
    """
    dhdx = (np.roll(h, -1, axis=1) - np.roll(h, 1, axis=1)) / (2.0 * texel_size)
    dhdrow = (np.roll(h, -1, axis=0) - np.roll(h, 1, axis=0)) / (2.0 * texel_size)
    nx = -dhdx * strength
    ny = dhdrow * strength
    nz = np.ones_like(h)
    inv = 1.0 / np.sqrt(nx * nx + ny * ny + nz * nz)
    return np.stack([nx * inv, ny * inv, nz * inv], axis=-1)


def encode_normal(n):
    return np.clip(np.round((n * 0.5 + 0.5) * 255.0), 0, 255).astype(np.uint8)


def to_u8(rgb01):
    return np.clip(np.round(rgb01 * 255.0), 0, 255).astype(np.uint8)


def srgb_to_linear(c):
    c = np.asarray(c, dtype=np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def lerp(a, b, t):
    """a + (b - a) * t; a 2-D weight t is broadcast over colours (shape (3,) or (H, W, 3))."""
    a, b, t = np.asarray(a), np.asarray(b), np.asarray(t)
    if t.ndim == 2 and (a.ndim in (1, 3) or b.ndim in (1, 3)):
        t = t[..., None]
    return a * (1.0 - t) + b * t


def col(r, g, b):
    return np.array([r, g, b], dtype=np.float64) / 255.0


def polygon_mask(n, polys, supersample=4):
    """Antialiased coverage mask of polygons given in [0,1]^2 image coordinates."""
    big = n * supersample
    img = Image.new("L", (big, big), 0)
    draw = ImageDraw.Draw(img)
    for poly in polys:
        draw.polygon([(x * big, y * big) for x, y in poly], fill=255)
    img = img.resize((n, n), Image.BOX)
    return np.asarray(img, dtype=np.float64) / 255.0


def line_mask(n, lines, width_px, supersample=4):
    big = n * supersample
    img = Image.new("L", (big, big), 0)
    draw = ImageDraw.Draw(img)
    for (x0, y0, x1, y1) in lines:
        draw.line([(x0 * big, y0 * big), (x1 * big, y1 * big)], fill=255,
                  width=max(1, int(round(width_px * supersample))))
    img = img.resize((n, n), Image.BOX)
    return np.asarray(img, dtype=np.float64) / 255.0


# ---------------------------------------------------------------------------
# Wooden crate: one face = one texture, planks + diagonal brace + steel frame
# ---------------------------------------------------------------------------

FRAME = 0.085          # steel frame width (face units)
N_PLANKS = 5
BRACE_HALF = 0.062     # half width of the diagonal brace
RIVET_R = 0.020
CORNER_PLATE = 0.15


def crate_rivets():
    """Rivet centres (u, v) on the frame: corner plates and along the edges."""
    c = FRAME * 0.5
    pts = []
    for u in (c, 1.0 - c):
        for v in (c, 1.0 - c):
            pts.append((u, v))
    for t in (0.32, 0.5, 0.68):
        pts += [(t, c), (t, 1.0 - c), (c, t), (1.0 - c, t)]
    # second rivet on each corner plate, along the plate's diagonal
    d = CORNER_PLATE * 0.72
    for (u, v) in ((d, d), (1 - d, d), (d, 1 - d), (1 - d, 1 - d)):
        pts.append((u, v))
    return pts


def wood_pattern(rng, a, b, ring_freq, ring_offset):
    """Wood colour factor and relief for grain running along a (across b)."""
    warp = fbm(rng, a * 0.5, b * 0.5, 3, 6, octaves=3)
    rings = b * ring_freq + 3.0 * warp + ring_offset
    ring = 0.5 + 0.5 * np.sin(2.0 * math.pi * rings)
    late = ring ** 4                       # thin dark late-wood lines
    fibre_n = PeriodicNoise(rng, 8, 256)
    fibres = fibre_n(a * 8.0, b * 256.0 + warp * 20.0)
    fibres2 = PeriodicNoise(rng, 32, 512)(a * 32.0, b * 512.0)
    tone = 1.0 - 0.30 * late - 0.10 * (fibres - 0.5) - 0.06 * (fibres2 - 0.5)
    relief = -0.0005 * late - 0.00025 * fibres2
    return tone, relief


def make_crate(n):
    rng = np.random.RandomState(20240607)
    y, x = np.mgrid[0:n, 0:n]
    u = (x + 0.5) / n
    v = (y + 0.5) / n

    # --- regions -----------------------------------------------------------
    edge_dist = np.minimum(np.minimum(u, 1.0 - u), np.minimum(v, 1.0 - v))
    frame_cov = smoothstep(FRAME + 0.004, FRAME - 0.004, edge_dist)  # 1 on the frame
    inner = (edge_dist > FRAME - 0.01)

    # corner plates: squares in each corner, on top of the frame
    cu = np.minimum(u, 1.0 - u)
    cv = np.minimum(v, 1.0 - v)
    plate_d = np.maximum(cu, cv)
    plate_cov = smoothstep(CORNER_PLATE + 0.003, CORNER_PLATE - 0.003, plate_d)
    # clip the plate's inner corner at 45 degrees
    plate_cov *= smoothstep(CORNER_PLATE * 1.55 + 0.004, CORNER_PLATE * 1.55 - 0.004, cu + cv)

    # diagonal brace from bottom-left to top-right (asymmetric: mirroring shows)
    # distance to the line u + v = 1 (image coords, v down)
    brace_s = (u + v - 1.0) / math.sqrt(2.0)
    brace_t = (u - v) / math.sqrt(2.0)   # along the brace
    brace_cov = smoothstep(BRACE_HALF + 0.004, BRACE_HALF - 0.004, np.abs(brace_s))

    # planks (horizontal), inside the frame
    inner_v = (v - FRAME) / (1.0 - 2.0 * FRAME)
    plank_f = inner_v * N_PLANKS
    plank_i = np.clip(np.floor(plank_f), 0, N_PLANKS - 1).astype(np.int64)
    plank_frac = plank_f - np.floor(plank_f)
    groove_d = np.minimum(plank_frac, 1.0 - plank_frac) / N_PLANKS * (1.0 - 2.0 * FRAME)
    groove = smoothstep(0.0065, 0.0015, groove_d)   # 1 in the groove between planks

    # --- height field (face units: 1 = crate edge length) -------------------
    plank_tilt = rng.uniform(-0.0015, 0.0015, size=N_PLANKS)
    plank_off = rng.uniform(0.0, 10.0, size=N_PLANKS)
    plank_tint = rng.uniform(0.86, 1.1, size=N_PLANKS)
    plank_hue = rng.uniform(-0.05, 0.05, size=N_PLANKS)

    wood_tone, wood_relief = wood_pattern(rng, u, v, 22.0, plank_off[plank_i])
    bt = brace_t + 0.5
    bs = brace_s + 0.5
    brace_tone, brace_relief = wood_pattern(rng, bt, bs, 26.0, 3.3)

    plank_warp = fbm(rng, u, v, 4, 4, octaves=2) - 0.5
    h = plank_tilt[plank_i] * (plank_frac - 0.5) + 0.001 * plank_warp + wood_relief
    h = h - 0.006 * groove

    brace_h = 0.009 + brace_relief + 0.0008 * (fbm(rng, bt, bs, 3, 3, octaves=2) - 0.5)
    # the brace's edges are rounded over a few texels
    brace_round = smoothstep(BRACE_HALF, BRACE_HALF - 0.010, np.abs(brace_s))
    h = lerp(h, brace_h - 0.004 * (1.0 - brace_round), brace_cov)

    frame_noise = fbm(rng, u, v, 16, 16, octaves=3) - 0.5
    frame_h = 0.016 + 0.0004 * frame_noise
    # rounded inner lip and slightly rounded outer (cube) edge
    frame_h -= 0.005 * smoothstep(FRAME - 0.012, FRAME, edge_dist)
    frame_h -= 0.004 * smoothstep(0.012, 0.0, edge_dist)
    frame_h += 0.004 * plate_cov
    h = lerp(h, frame_h, frame_cov)

    rivet_cov = np.zeros((n, n))
    rivet_shade = np.zeros((n, n))
    for (ru, rv) in crate_rivets():
        d = np.sqrt((u - ru) ** 2 + (v - rv) ** 2) / RIVET_R
        dome = np.sqrt(np.clip(1.0 - d * d, 0.0, 1.0))
        h += 0.010 * dome
        rivet_cov = np.maximum(rivet_cov, smoothstep(1.05, 0.9, d))
        rivet_shade = np.maximum(rivet_shade, dome)

    h = blur(h, 0.7)

    # --- stencil paint (asymmetric marks: an arrow pointing right, a code bar)
    arrow = [(0.19, 0.27), (0.33, 0.27), (0.33, 0.22), (0.43, 0.31),
             (0.33, 0.40), (0.33, 0.35), (0.19, 0.35)]
    code = [[(0.60, 0.74), (0.64, 0.74), (0.64, 0.82), (0.60, 0.82)],
            [(0.66, 0.74), (0.68, 0.74), (0.68, 0.82), (0.66, 0.82)],
            [(0.70, 0.74), (0.78, 0.74), (0.78, 0.82), (0.70, 0.82)],
            [(0.60, 0.84), (0.78, 0.84), (0.78, 0.855), (0.60, 0.855)]]
    paint = polygon_mask(n, [arrow] + code)
    wear = fbm(rng, u, v, 24, 24, octaves=3)
    paint *= smoothstep(0.22, 0.34, wear) * (1.0 - brace_cov) * (1.0 - frame_cov)

    # --- ambient occlusion from the height field ----------------------------
    ao_raw = np.maximum(blur(h, 6.0) - h, 0.0)
    ao = np.clip(1.0 - ao_raw * 70.0, 0.45, 1.0)

    # --- diffuse -----------------------------------------------------------
    wood_light = col(172, 124, 76)
    wood_dark = col(116, 78, 46)
    tint = plank_tint[plank_i][..., None]
    hue = plank_hue[plank_i][..., None] * np.array([1.0, 0.2, -0.8])
    wood_var = fbm(rng, u, v, 6, 3, octaves=3)
    wood = lerp(wood_dark, wood_light, np.clip(wood_tone * 0.8 + 0.3 * wood_var - 0.05, 0, 1))
    wood = wood * tint + hue * 0.3
    brace_col = lerp(wood_dark, wood_light, np.clip(brace_tone * 0.85 + 0.25 * wood_var, 0, 1))
    brace_col = brace_col * 0.97
    wood = lerp(wood, brace_col, brace_cov)
    wood = lerp(wood, col(55, 35, 20), groove * 0.85)
    wood = lerp(wood, col(34, 30, 28), paint * 0.85)

    steel_a = col(86, 90, 96)
    steel_b = col(128, 132, 138)
    steel = lerp(steel_a, steel_b, fbm(rng, u, v, 8, 8, octaves=4))
    steel = lerp(steel, steel * np.array([0.86, 0.88, 0.92]), plate_cov)
    rust_n = fbm(rng, u, v, 10, 10, octaves=4)
    rust = smoothstep(0.64, 0.78, rust_n + 0.12 * smoothstep(0.03, 0.0, np.abs(edge_dist - FRAME)))
    rust = rust * (1.0 - rivet_cov * 0.5)
    steel = lerp(steel, col(118, 70, 38) * (0.8 + 0.4 * rust_n[..., None]), rust * 0.85)
    # scratches on the frame
    lines = []
    for _ in range(90):
        x0, y0 = rng.rand(2)
        ang = rng.uniform(0, math.pi)
        ln = rng.uniform(0.01, 0.05)
        lines.append((x0, y0, x0 + math.cos(ang) * ln, y0 + math.sin(ang) * ln))
    scratches = line_mask(n, lines, 0.8) * (1.0 - rust)
    steel = steel + scratches[..., None] * 0.18
    steel = lerp(steel, col(150, 152, 156), rivet_cov * (0.2 + 0.6 * rivet_shade))

    diffuse = lerp(wood, steel, frame_cov + (1.0 - frame_cov) * rivet_cov)
    diffuse = diffuse * ao[..., None]

    # --- specular colour (sRGB) and glossiness -----------------------------
    metal = np.clip(frame_cov + rivet_cov, 0.0, 1.0)
    spec_steel = 0.74 + 0.14 * (fbm(rng, u, v, 32, 32, octaves=3) - 0.5) + 0.2 * scratches
    spec_steel = spec_steel * (1.0 - 0.8 * rust)
    spec_wood = 0.05 + 0.02 * wood_var + 0.03 * paint
    spec_val = spec_wood * (1.0 - metal) + spec_steel * metal
    spec_rgb = np.stack([spec_val * 0.97, spec_val * 0.99, spec_val], axis=-1)
    spec_rgb *= np.clip(ao, 0.6, 1.0)[..., None]

    g_steel = gloss_from_shininess(SHININESS["steel"])
    g_rivet = gloss_from_shininess(SHININESS["rivet"])
    g_rust = gloss_from_shininess(SHININESS["rust"])
    g_wood = gloss_from_shininess(SHININESS["wood"])
    g_paint = gloss_from_shininess(SHININESS["paint"])
    gloss_metal = g_steel + (g_rivet - g_steel) * rivet_cov
    gloss_metal = gloss_metal + (g_rust - gloss_metal) * rust
    gloss_wood = g_wood + (g_paint - g_wood) * paint
    gloss = gloss_wood * (1.0 - metal) + gloss_metal * metal

    normal = height_to_normal(h, 1.0 / n)

    return {
        "diffuse": to_u8(diffuse),
        "specgloss": np.concatenate([to_u8(spec_rgb), to_u8(gloss)[..., None]], axis=-1),
        "normal": encode_normal(normal),
        "height": h,
    }


# ---------------------------------------------------------------------------
# Floor: stone flags in an offset pattern, 4 x 4 per texture repeat
# ---------------------------------------------------------------------------

FLOOR_ROWS = 4
FLOOR_COLS = 4
FLOOR_TEXEL_WORLD = 2.0 / FLOOR_SIZE   # one repeat = 2 world units


def make_floor(n):
    rng = np.random.RandomState(19740321)
    y, x = np.mgrid[0:n, 0:n]
    u = (x + 0.5) / n
    v = (y + 0.5) / n

    # jitter the joints a little with a tiling noise so the tiles are not perfect
    jx = (fbm(rng, u, v, 8, 8, octaves=3) - 0.5) * 0.010
    jy = (fbm(rng, u, v, 8, 8, octaves=3) - 0.5) * 0.010
    ru = u * FLOOR_COLS
    rv = v * FLOOR_ROWS + jy * FLOOR_ROWS
    row = np.floor(rv).astype(np.int64) % FLOOR_ROWS
    ru = ru + 0.5 * (row % 2) + jx * FLOOR_COLS
    colu = np.floor(ru).astype(np.int64) % FLOOR_COLS
    fu = ru - np.floor(ru)
    fv = rv - np.floor(rv)
    tile_id = row * FLOOR_COLS + colu
    # distance to the tile edge in world units (a tile is 0.5 x 0.5 units)
    tile_world = 2.0 / FLOOR_COLS
    ed = np.minimum(np.minimum(fu, 1.0 - fu), np.minimum(fv, 1.0 - fv)) * tile_world
    chip = (fbm(rng, u, v, 32, 32, octaves=3) - 0.5) * 0.010
    ed = ed + chip

    n_tiles = FLOOR_ROWS * FLOOR_COLS
    t_height = rng.uniform(-0.002, 0.002, size=n_tiles)
    t_tilt_u = rng.uniform(-0.004, 0.004, size=n_tiles)
    t_tilt_v = rng.uniform(-0.004, 0.004, size=n_tiles)
    t_tone = rng.uniform(0.82, 1.12, size=n_tiles)
    t_warm = rng.uniform(-0.06, 0.06, size=n_tiles)
    t_polish = rng.uniform(0.75, 1.15, size=n_tiles)

    mortar_half = 0.010          # world units
    bevel = 0.016
    top = smoothstep(mortar_half, mortar_half + bevel, ed)   # 0 in mortar, 1 on tile tops

    surf = fbm(rng, u, v, 16, 16, octaves=5)
    pits_n = PeriodicNoise(rng, 128, 128)(u * 128.0, v * 128.0)
    pits = smoothstep(0.86, 0.97, pits_n)
    h_tile = (t_height[tile_id] + t_tilt_u[tile_id] * (fu - 0.5)
              + t_tilt_v[tile_id] * (fv - 0.5) + 0.0025 * (surf - 0.5) - 0.0015 * pits)
    mortar_n = fbm(rng, u, v, 64, 64, octaves=2)
    h_mortar = -0.014 + 0.0015 * (mortar_n - 0.5)
    # rounded tile edges: top * sqrt-ish profile
    profile = np.sqrt(top)
    h = h_mortar + (h_tile - h_mortar) * profile
    h = blur(h, 0.7)

    ao_raw = np.maximum(blur(h, 5.0) - h, 0.0)
    ao = np.clip(1.0 - ao_raw * 60.0, 0.5, 1.0)

    # diffuse
    stone_a = col(104, 99, 91)
    stone_b = col(150, 143, 131)
    mott = fbm(rng, u, v, 8, 8, octaves=5)
    stone = lerp(stone_a, stone_b, np.clip(mott * 1.3 - 0.15, 0, 1))
    warm = t_warm[tile_id][..., None] * np.array([1.0, 0.3, -0.9])
    stone = stone * t_tone[tile_id][..., None] + warm * 0.5
    specks = smoothstep(0.86, 0.97, PeriodicNoise(rng, 256, 256)(u * 256.0, v * 256.0))
    stone = lerp(stone, col(78, 74, 69), specks * 0.35)
    stone = lerp(stone, col(95, 90, 82), pits * 0.7)
    mortar = lerp(col(70, 66, 60), col(94, 89, 80), mortar_n)
    diffuse = lerp(mortar, stone, top) * ao[..., None]

    # specular: tiles slightly shiny (polished where worn), mortar dull
    wear = fbm(rng, u, v, 4, 4, octaves=3)
    spec_tile = (0.30 + 0.12 * wear) * t_polish[tile_id] * (1.0 - 0.6 * pits) * (1.0 - 0.4 * specks)
    spec_val = 0.04 + (spec_tile - 0.04) * top
    spec_val = spec_val * np.clip(ao, 0.6, 1.0)
    spec_rgb = np.stack([spec_val, spec_val * 0.99, spec_val * 0.97], axis=-1)
    g_tile = gloss_from_shininess(SHININESS["tile"])
    g_mortar = gloss_from_shininess(SHININESS["mortar"])
    gloss = g_mortar + (g_tile - g_mortar) * top * (0.9 + 0.2 * wear) * (1.0 - 0.5 * pits)

    normal = height_to_normal(h, FLOOR_TEXEL_WORLD)
    return {
        "diffuse": to_u8(diffuse),
        "specgloss": np.concatenate([to_u8(spec_rgb), to_u8(gloss)[..., None]], axis=-1),
        "normal": encode_normal(normal),
        "height": h,
    }


# ---------------------------------------------------------------------------
# Self-checks of the conventions
# ---------------------------------------------------------------------------


def check_normal_convention(crate):
    # 1) a synthetic Gaussian bump in the middle of a 64 x 64 field
    m = 64
    yy, xx = np.mgrid[0:m, 0:m]
    c = m // 2
    bump = 0.1 * np.exp(-(((xx - c) ** 2 + (yy - c) ** 2) / (2.0 * 6.0 ** 2)))
    enc = encode_normal(height_to_normal(bump, 1.0 / m))
    above, below = enc[c - 6, c], enc[c + 6, c]     # rows grow downward: c - 6 is above
    left, right = enc[c, c - 6], enc[c, c + 6]
    assert above[1] > 150, "bump top side must point image-up (green > 128): %r" % (above,)
    assert below[1] < 106, "bump bottom side must point image-down (green < 128): %r" % (below,)
    assert right[0] > 150 and left[0] < 106, "bump right side must point +X (red > 128)"
    assert 126 <= enc[c, c][0] <= 129 and 126 <= enc[c, c][1] <= 129 and enc[c, c][2] == 255
    # 2) the same on a real rivet of the crate normal map (top-middle rivet)
    nmap = crate["normal"]
    n = nmap.shape[0]
    ru, rv = 0.5, FRAME * 0.5
    px, py = int(ru * n), int(rv * n)
    off = max(2, int(RIVET_R * n * 0.5))
    assert nmap[py - off, px][1] > 140, "rivet top side green %d" % nmap[py - off, px][1]
    assert nmap[py + off, px][1] < 116, "rivet bottom side green %d" % nmap[py + off, px][1]
    assert nmap[py, px + off][0] > 140 and nmap[py, px - off][0] < 116, "rivet red"
    # 3) every encoded normal points out of the surface
    assert int(crate["normal"][..., 2].min()) > 128


def tangent_sign(p, uv, tri):
    """glTF handedness w of a triangle: bitangent = cross(N, T) * w, B toward image-up."""
    i0, i1, i2 = tri
    e1, e2 = p[i1] - p[i0], p[i2] - p[i0]
    d1, d2 = uv[i1] - uv[i0], uv[i2] - uv[i0]
    r = 1.0 / (d1[0] * d2[1] - d2[0] * d1[1])
    t = (e1 * d2[1] - e2 * d1[1]) * r        # dP/du
    b_v = (e2 * d1[0] - e1 * d2[0]) * r      # dP/dv (v grows down the image)
    nrm = np.cross(e1, e2)
    return 1.0 if np.dot(np.cross(nrm, t), -b_v) > 0 else -1.0


# ---------------------------------------------------------------------------
# Geometry
# ---------------------------------------------------------------------------

# (name, normal, image-right, image-up, mirrored U)
CRATE_FACES = [
    ("+Z", (0, 0, 1), (1, 0, 0), (0, 1, 0), False),
    ("-Z", (0, 0, -1), (-1, 0, 0), (0, 1, 0), False),
    ("+X", (1, 0, 0), (0, 0, -1), (0, 1, 0), True),     # U reversed: mirrored texture
    ("-X", (-1, 0, 0), (0, 0, 1), (0, 1, 0), False),
    ("+Y", (0, 1, 0), (0, 0, -1), (-1, 0, 0), False),   # top: texture turned 90 degrees
    ("-Y", (0, -1, 0), (1, 0, 0), (0, 0, 1), False),
]


def make_crate_mesh():
    pos, nrm, uv, idx = [], [], [], []
    for (_, nv, rv, upv, mirrored) in CRATE_FACES:
        nv, rv, upv = (np.array(a, dtype=np.float64) for a in (nv, rv, upv))
        assert np.allclose(np.cross(rv, upv), nv)
        c = nv * 0.5
        base = len(pos)
        corners = [(-1, 1, 0.0, 0.0), (-1, -1, 0.0, 1.0), (1, -1, 1.0, 1.0), (1, 1, 1.0, 0.0)]
        for (sr, su, tu, tv) in corners:
            pos.append(c + rv * 0.5 * sr + upv * 0.5 * su)
            nrm.append(nv)
            uv.append((1.0 - tu if mirrored else tu, tv))
        idx += [base, base + 1, base + 2, base, base + 2, base + 3]
    return np.array(pos), np.array(nrm), np.array(uv), np.array(idx)


def make_floor_mesh(size=10.0, repeats=5.0):
    hs = size * 0.5
    # image-right = +X, image-up = -Z (away from the default camera)
    pos = np.array([(-hs, 0, -hs), (-hs, 0, hs), (hs, 0, hs), (hs, 0, -hs)], dtype=np.float64)
    nrm = np.array([(0, 1, 0)] * 4, dtype=np.float64)
    uv = np.array([(0, 0), (0, repeats), (repeats, repeats), (repeats, 0)], dtype=np.float64)
    idx = np.array([0, 1, 2, 0, 2, 3])
    return pos, nrm, uv, idx


def check_geometry(crate_mesh, floor_mesh):
    pos, nrm, uv, idx = crate_mesh
    assert len(pos) == 24 and len(idx) == 36
    for f, (name, nv, _, _, mirrored) in enumerate(CRATE_FACES):
        for tri in (idx[6 * f:6 * f + 3], idx[6 * f + 3:6 * f + 6]):
            geo_n = np.cross(pos[tri[1]] - pos[tri[0]], pos[tri[2]] - pos[tri[0]])
            assert np.dot(geo_n, nv) > 0, "face %s winding must be CCW from outside" % name
            w = tangent_sign(pos, uv, tri)
            assert w == (-1.0 if mirrored else 1.0), "face %s handedness %r" % (name, w)
    pos, nrm, uv, idx = floor_mesh
    geo_n = np.cross(pos[idx[1]] - pos[idx[0]], pos[idx[2]] - pos[idx[0]])
    assert geo_n[1] > 0 and tangent_sign(pos, uv, idx[0:3]) == 1.0


# ---------------------------------------------------------------------------
# glTF writer
# ---------------------------------------------------------------------------


class BinBuilder:
    def __init__(self):
        self.data = bytearray()
        self.views = []
        self.accessors = []

    def _view(self, raw, target):
        while len(self.data) % 4:
            self.data.append(0)
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(raw), "target": target}
        self.data += raw
        self.views.append(view)
        return len(self.views) - 1

    def add_vec(self, arr, type_name, with_minmax=False):
        a = np.ascontiguousarray(arr, dtype="<f4")
        view = self._view(a.tobytes(), 34962)
        acc = {"bufferView": view, "componentType": 5126, "count": int(a.shape[0]), "type": type_name}
        if with_minmax:
            acc["max"] = [float(x) for x in a.max(axis=0)]
            acc["min"] = [float(x) for x in a.min(axis=0)]
        self.accessors.append(acc)
        return len(self.accessors) - 1

    def add_indices(self, idx):
        a = np.ascontiguousarray(idx, dtype="<u2")
        assert int(np.asarray(idx).max()) < 65535
        view = self._view(a.tobytes(), 34963)
        self.accessors.append({"bufferView": view, "componentType": 5123,
                               "count": int(a.shape[0]), "type": "SCALAR"})
        return len(self.accessors) - 1

    def finish(self):
        while len(self.data) % 4:
            self.data.append(0)
        return bytes(self.data)


def add_mesh(bb, name, mesh, material):
    pos, nrm, uv, idx = mesh
    nrm = nrm / np.linalg.norm(nrm, axis=1, keepdims=True)
    attrs = {
        "POSITION": bb.add_vec(pos, "VEC3", with_minmax=True),
        "NORMAL": bb.add_vec(nrm, "VEC3"),
        "TEXCOORD_0": bb.add_vec(uv, "VEC2"),
    }
    return {"name": name, "primitives": [{"attributes": attrs, "indices": bb.add_indices(idx),
                                          "material": material, "mode": 4}]}


def material(name, tex_base, metallic, roughness, scale=1.0):
    d, sg, nm = tex_base, tex_base + 1, tex_base + 2
    return {
        "name": name,
        "pbrMetallicRoughness": {
            "baseColorTexture": {"index": d},
            "metallicFactor": metallic,
            "roughnessFactor": roughness,
        },
        "normalTexture": {"index": nm, "scale": scale},
        "extensions": {
            "KHR_materials_pbrSpecularGlossiness": {
                "diffuseFactor": [1.0, 1.0, 1.0, 1.0],
                "diffuseTexture": {"index": d},
                "specularFactor": [1.0, 1.0, 1.0],
                "glossinessFactor": 1.0,
                "specularGlossinessTexture": {"index": sg},
            }
        },
    }


TEXTURE_FILES = [
    ("crate", "diffuse"), ("crate", "specgloss"), ("crate", "normal"),
    ("floor", "diffuse"), ("floor", "specgloss"), ("floor", "normal"),
]

SMALL_CRATE_YAW_DEG = -40.0
SMALL_CRATE_SCALE = 0.6
SMALL_CRATE_POS = (-1.25, 0.3, 0.75)


def build_gltf(bin_name):
    bb = BinBuilder()
    crate_mesh = make_crate_mesh()
    floor_mesh = make_floor_mesh()
    check_geometry(crate_mesh, floor_mesh)
    meshes = [add_mesh(bb, "crate", crate_mesh, 0), add_mesh(bb, "floor", floor_mesh, 1)]
    half = math.radians(SMALL_CRATE_YAW_DEG) * 0.5
    gltf = {
        "asset": {"version": "2.0", "generator": GENERATOR,
                  "copyright": "vkphong project; procedurally generated by " + GENERATOR},
        "extensionsUsed": ["KHR_materials_pbrSpecularGlossiness"],
        "scene": 0,
        "scenes": [{"name": "default_scene", "nodes": [0]}],
        "nodes": [
            {"name": "root", "children": [1, 2, 3]},
            {"name": "crate", "mesh": 0, "translation": [0.0, 0.5, 0.0]},
            {"name": "crate_small", "mesh": 0,
             "translation": [float(c) for c in SMALL_CRATE_POS],
             "rotation": [0.0, round(math.sin(half), 9), 0.0, round(math.cos(half), 9)],
             "scale": [SMALL_CRATE_SCALE] * 3},
            {"name": "floor", "mesh": 1},
        ],
        "meshes": meshes,
        "materials": [
            material("crate", 0, 0.0, 0.7),
            material("floor_stone", 3, 0.0, 0.6),
        ],
        "textures": [{"name": "%s_%s" % ft, "sampler": 0, "source": i}
                     for i, ft in enumerate(TEXTURE_FILES)],
        "images": [{"name": "%s_%s" % ft, "uri": "%s_%s.png" % ft, "mimeType": "image/png"}
                   for ft in TEXTURE_FILES],
        "samplers": [{"magFilter": 9729, "minFilter": 9987, "wrapS": 10497, "wrapT": 10497}],
        "accessors": bb.accessors,
        "bufferViews": bb.views,
    }
    data = bb.finish()
    gltf["buffers"] = [{"name": "default_scene", "uri": bin_name, "byteLength": len(data)}]
    return gltf, data


# ---------------------------------------------------------------------------
# Output
# ---------------------------------------------------------------------------


def save_png(arr, path):
    mode = {3: "RGB", 4: "RGBA"}[arr.shape[2]]
    img = Image.fromarray(np.ascontiguousarray(arr), mode)
    # no pnginfo, no tIME chunk: PIL writes IHDR, IDAT and IEND only
    img.save(path, format="PNG", optimize=False, compress_level=9)


def shade_preview(normal_u8, diffuse_u8=None):
    """Lambert shading of a normal map by a light from the image's upper left."""
    n = normal_u8.astype(np.float64) / 255.0 * 2.0 - 1.0
    light = np.array([-0.5, 0.5, 0.7])
    light /= np.linalg.norm(light)
    lam = np.clip(n @ light, 0.0, 1.0)
    if diffuse_u8 is None:
        return to_u8(np.repeat(lam[..., None], 3, axis=-1))
    return to_u8(np.clip(diffuse_u8 / 255.0 * (0.25 + 0.95 * lam[..., None]), 0, 1))


def write_preview(textures, path, tile=256):
    rows = []
    for name in ("crate", "floor"):
        t = textures[name]
        cells = [t["diffuse"], t["specgloss"][..., :3],
                 np.repeat(t["specgloss"][..., 3:4], 3, axis=-1),
                 t["normal"], shade_preview(t["normal"]), shade_preview(t["normal"], t["diffuse"])]
        rows.append(cells)
    labels = ["diffuse", "specular rgb", "gloss (alpha)", "normal", "normal lit from upper-left",
              "diffuse x lit"]
    w = tile * len(labels)
    sheet = Image.new("RGB", (w, 16 + tile * len(rows)), (30, 30, 30))
    draw = ImageDraw.Draw(sheet)
    for i, lab in enumerate(labels):
        draw.text((i * tile + 4, 2), lab, fill=(230, 230, 230))
    for r, cells in enumerate(rows):
        for i, c in enumerate(cells):
            im = Image.fromarray(np.ascontiguousarray(c), "RGB").resize((tile, tile), Image.LANCZOS)
            sheet.paste(im, (i * tile, 16 + r * tile))
    sheet.save(path)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--out", default=os.path.join(here, "..", "assets", "default_scene"),
                    help="output folder (default: assets/default_scene)")
    ap.add_argument("--preview", default="/tmp/default_scene_preview.png",
                    help="contact sheet of all textures ('' for none)")
    args = ap.parse_args()
    out = os.path.normpath(args.out)
    os.makedirs(out, exist_ok=True)

    textures = {"crate": make_crate(CRATE_SIZE), "floor": make_floor(FLOOR_SIZE)}
    check_normal_convention(textures["crate"])

    gltf, data = build_gltf("default_scene.bin")
    written = []
    for (obj, kind) in TEXTURE_FILES:
        p = os.path.join(out, "%s_%s.png" % (obj, kind))
        save_png(textures[obj][kind], p)
        written.append(p)
    with open(os.path.join(out, "default_scene.bin"), "wb") as f:
        f.write(data)
    written.append(os.path.join(out, "default_scene.bin"))
    text = json.dumps(gltf, indent=2, ensure_ascii=True) + "\n"
    with open(os.path.join(out, "default_scene.gltf"), "w", encoding="ascii", newline="\n") as f:
        f.write(text)
    written.append(os.path.join(out, "default_scene.gltf"))

    if args.preview:
        write_preview(textures, args.preview)
    total = 0
    for p in written:
        sz = os.path.getsize(p)
        total += sz
        print("%8d  %s" % (sz, os.path.relpath(p)))
    print("%8d  total bytes" % total)
    for k in ("steel", "rivet", "wood", "tile", "mortar"):
        g = gloss_byte(SHININESS[k]) / 255.0
        print("gloss %-6s alpha %3d -> shininess %.1f" % (k, gloss_byte(SHININESS[k]), shininess_from_gloss(g)))


if __name__ == "__main__":
    main()
