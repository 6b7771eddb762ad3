#!/usr/bin/python3
"""Generate the office world's textures (assets/textures/*.png) with a fixed seed.

High-contrast, natural-looking, non-repetitive patterns so that a KLT tracker finds plenty of
corners: brick, wood grain, posters (random shapes), carpet and tiles (multi-scale noise),
book spines, cardboard, ceiling panels. Only numpy and the standard library (PNG via zlib).
Usage: /usr/bin/python3 tools/make_textures.py [--out assets/textures] [--seed 20260101]
"""
import argparse
import os
import struct
import zlib

import numpy as np


# ---------------------------------------------------------------- PNG writer (RGB, 8 bit)
def _paeth(a, b, c):
    p = a + b - c
    pa, pb, pc = np.abs(p - a), np.abs(p - b), np.abs(p - c)
    return np.where((pa <= pb) & (pa <= pc), a, np.where(pb <= pc, b, c))


def _filtered_rows(img):
    """Per row, the PNG filter (0-4) with the smallest sum of |residual| (libpng heuristic)."""
    x = img.reshape(img.shape[0], -1).astype(np.int16)
    bpp = 3
    a = np.zeros_like(x); a[:, bpp:] = x[:, :-bpp]
    b = np.zeros_like(x); b[1:] = x[:-1]
    c = np.zeros_like(x); c[1:, bpp:] = x[:-1, :-bpp]
    cands = [x, x - a, x - b, x - (a + b) // 2, x - _paeth(a, b, c)]
    cands = [(f % 256).astype(np.uint8) for f in cands]
    cost = np.stack([np.abs(f.astype(np.int8).astype(np.int32)).sum(axis=1) for f in cands])
    best = cost.argmin(axis=0)
    out = bytearray()
    for r, k in enumerate(best):
        out.append(int(k))
        out += cands[k][r].tobytes()
    return bytes(out)


def write_png(path, img):
    img = np.ascontiguousarray(np.clip(img, 0, 255).astype(np.uint8))
    h, w, _ = img.shape

    def chunk(tag, data):
        body = tag + data
        return struct.pack(">I", len(data)) + body + struct.pack(">I", zlib.crc32(body) & 0xFFFFFFFF)

    png = b"\x89PNG\r\n\x1a\n"
    png += chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
    png += chunk(b"IDAT", zlib.compress(_filtered_rows(img), 9))
    png += chunk(b"IEND", b"")
    with open(path, "wb") as f:
        f.write(png)


# ---------------------------------------------------------------- noise helpers
def value_noise(rng, n, cells):
    """Tileable smooth noise in [0, 1] on an n x n grid, `cells` random values per side."""
    g = rng.random((cells, cells))
    t = np.arange(n) * cells / n
    i0 = np.floor(t).astype(int)
    f = t - i0
    f = f * f * (3 - 2 * f)  # smoothstep
    i1 = (i0 + 1) % cells
    rows = g[i0] * (1 - f)[:, None] + g[i1] * f[:, None]
    return rows[:, i0] * (1 - f)[None, :] + rows[:, i1] * f[None, :]


def fractal_noise(rng, n, base=4, octaves=5):
    acc, amp, tot = np.zeros((n, n)), 1.0, 0.0
    for o in range(octaves):
        cells = min(base * 2 ** o, n)
        acc += amp * value_noise(rng, n, cells)
        tot += amp
        amp *= 0.55
    return acc / tot


def stretch(x):
    lo, hi = np.percentile(x, 2), np.percentile(x, 98)
    return np.clip((x - lo) / max(hi - lo, 1e-9), 0, 1)


def colorize(t, c0, c1):
    c0, c1 = np.array(c0, float), np.array(c1, float)
    return c0 + (c1 - c0) * t[..., None]


# ---------------------------------------------------------------- textures
def brick(rng, n=256):
    img = np.zeros((n, n, 3))
    rows, bw, mortar = n // 32, 64, 3
    bh = n // rows
    grain = fractal_noise(rng, n, 8, 4)
    for r in range(rows):
        off = (bw // 2) * (r % 2)
        for k in range(-1, n // bw + 1):
            x0 = k * bw + off
            tone = np.array([150, 62, 45]) * rng.uniform(0.6, 1.25) + rng.normal(0, 12, 3)
            xs = np.arange(max(x0, 0), min(x0 + bw, n))
            if xs.size:
                img[r * bh:(r + 1) * bh, xs] = tone
    img *= (0.75 + 0.5 * grain)[..., None]
    yy, xx = np.mgrid[0:n, 0:n]
    joint = (yy % bh < mortar) | (((xx - (bw // 2) * ((yy // bh) % 2)) % bw) < mortar)
    img[joint] = np.array([205, 200, 190]) * (0.8 + 0.3 * grain[joint])[:, None]
    return img


def wood(rng, n=256):
    yy, xx = np.mgrid[0:n, 0:n] / n
    warp = fractal_noise(rng, n, 4, 4)
    rings = np.sin(2 * np.pi * (12 * xx + 3.0 * warp + 0.5 * np.sin(2 * np.pi * yy)))
    knots = fractal_noise(rng, n, 16, 3)
    t = stretch(0.6 * rings + 0.8 * knots)
    return colorize(t, (70, 38, 18), (200, 150, 95))


def poster(rng, n=256):
    """Random high-contrast shapes on a plain background, like posters and charts."""
    palette = rng.integers(0, 256, (6, 3))
    img = np.ones((n, n, 3)) * rng.integers(180, 256, 3)
    yy, xx = np.mgrid[0:n, 0:n]
    for _ in range(int(rng.integers(24, 34))):
        col = palette[rng.integers(0, 6)]
        kind = rng.integers(0, 3)
        cx, cy = rng.integers(0, n, 2)
        s = rng.integers(n // 24, n // 6)
        if kind == 0:
            m = (abs(xx - cx) < s) & (abs(yy - cy) < rng.integers(n // 24, n // 5))
        elif kind == 1:
            m = (xx - cx) ** 2 + (yy - cy) ** 2 < s * s
        else:
            m = (abs(xx - cx) + abs(yy - cy)) < s
        img[m] = col
    # "text" lines: short dark dashes
    for _ in range(int(rng.integers(10, 16))):
        y, x0 = rng.integers(4, n - 8), rng.integers(0, n // 2)
        x = x0
        while x < min(x0 + rng.integers(n // 4, n // 2), n - 4):
            w = int(rng.integers(3, 14))
            img[y:y + 4, x:x + w] = (20, 20, 30)
            x += w + int(rng.integers(2, 6))
    img[:6], img[-6:], img[:, :6], img[:, -6:] = 30, 30, 30, 30  # frame
    return img


def carpet(rng, n=256):
    blobs = fractal_noise(rng, n, 6, 5)
    fine = rng.random((n, n))
    t = stretch(0.85 * blobs + 0.15 * fine)
    base = colorize(t, (35, 45, 80), (150, 160, 190))
    spots = fractal_noise(rng, n, 24, 2) > 0.72
    base[spots] = base[spots] * 0.5 + np.array([170, 120, 60]) * 0.5
    return base


def tiles(rng, n=256):
    k = n // 64  # tiles per side
    ts = n // k
    img = np.zeros((n, n, 3))
    speck = fractal_noise(rng, n, 32, 3)
    for i in range(k):
        for j in range(k):
            tone = rng.uniform(120, 220)
            img[i * ts:(i + 1) * ts, j * ts:(j + 1) * ts] = tone * np.array([1.0, 0.97, 0.9])
    img *= (0.55 + 0.9 * stretch(speck))[..., None]
    yy, xx = np.mgrid[0:n, 0:n]
    for _ in range(300 * k * k // 16):  # terrazzo chips: small dark or coloured flecks
        cy, cx = rng.integers(0, n, 2)
        rad = rng.uniform(2.0, 6.0)
        chip = (yy - cy) ** 2 + (xx - cx) ** 2 < rad * rad
        img[chip] = rng.integers(0, 60, 3) if rng.random() < 0.75 else rng.integers(120, 250, 3)
    grout = (yy % ts < 3) | (xx % ts < 3)
    img[grout] = (60, 60, 65)
    return img


def books(rng, n=256):
    img = np.zeros((n, n, 3))
    shelf_h = n // 4
    for s in range(4):
        x = 0
        y0 = s * shelf_h
        img[y0:y0 + 8] = (90, 60, 35)  # shelf board
        while x < n:
            w = int(rng.integers(6, 22))
            h = int(rng.integers(shelf_h * 5 // 8, shelf_h - 10))
            col = rng.integers(20, 240, 3)
            img[y0 + shelf_h - h:y0 + shelf_h, x:x + w] = col
            band = y0 + shelf_h - h + int(rng.integers(6, max(7, h - 10)))
            img[band:band + 3, x + 1:x + w - 1] = 255 - col
            x += w + int(rng.integers(0, 3))
    return img


def cardboard(rng, n=256):
    t = stretch(fractal_noise(rng, n, 8, 5))
    img = colorize(t, (120, 85, 45), (210, 170, 110))
    img[n // 2 - 10:n // 2 + 10] *= 0.75  # tape
    for _ in range(6):  # printed labels
        y, x = rng.integers(4, n - 44, 2)
        img[y:y + 40, x:x + 60] = (235, 235, 230)
        img[y + 8:y + 14, x + 6:x + 50] = (20, 20, 20)
        img[y + 22:y + 28, x + 6:x + int(rng.integers(20, 54))] = (20, 20, 20)
    for _ in range(5):  # stamped arrows / symbols in dark ink
        y, x = rng.integers(8, n - 40, 2)
        img[y:y + 30, x + 10:x + 16] = (40, 30, 25)
        for k in range(12):
            img[y + k, x + 12 - k:x + 14 + k] = (40, 30, 25)
    img[:4], img[-4:], img[:, :4], img[:, -4:] = 60, 60, 60, 60  # darker edges
    return img


def plaster(rng, n=256):
    """Wall paint with strong blotches (stains, pinned notes): texture everywhere."""
    t = stretch(fractal_noise(rng, n, 4, 6))
    img = colorize(t, (95, 100, 90), (240, 235, 220))
    for _ in range(40 * n * n // 65536):  # pinned notes, some with a dark line of "writing"
        y, x = rng.integers(0, n - 30, 2)
        h, w = rng.integers(8, 26, 2)
        img[y:y + h, x:x + w] = rng.integers(40, 255, 3)
        if rng.random() < 0.6:
            img[y + h // 2:y + h // 2 + 2, x + 2:x + w - 2] = 25
    return img


def ceiling(rng, n=256):
    t = fractal_noise(rng, n, 16, 3)
    img = colorize(stretch(t), (170, 170, 165), (240, 240, 235))
    yy, xx = np.mgrid[0:n, 0:n]
    img[(yy % (n // 2) < 3) | (xx % (n // 2) < 3)] = (110, 110, 110)
    return img


# name -> (generator, size in px). Large surfaces get 512 px so that the pattern repeats only
# every 2-4 m (repeats confuse feature matching).
TEXTURES = {
    "brick": (brick, 512), "wood": (wood, 256), "carpet": (carpet, 256), "tiles": (tiles, 512),
    "books": (books, 256), "cardboard": (cardboard, 256), "plaster": (plaster, 512),
    "ceiling": (ceiling, 256), "poster_a": (poster, 256), "poster_b": (poster, 256),
    "poster_c": (poster, 256), "poster_d": (poster, 256),
}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", default=os.path.join(here, "..", "assets", "textures"))
    ap.add_argument("--seed", type=int, default=20260101)
    args = ap.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for i, (name, (fn, size)) in enumerate(sorted(TEXTURES.items())):
        rng = np.random.default_rng([args.seed, i])  # one stream per texture
        path = os.path.join(args.out, name + ".png")
        write_png(path, fn(rng, size))
        print(f"{path}: {os.path.getsize(path) // 1024} KiB")


if __name__ == "__main__":
    main()
