#!/usr/bin/env python3
"""Writes the PNG seed corpus (fuzz/corpus/png/): small images in every
colour type, bit depth and interlace the reader converts, plus a few damaged
ones.  Pure Python (zlib) so that the seeds do not come from the libpng the
reader uses.  Run once; the outputs are committed."""
import os, struct, sys, zlib

out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(os.path.dirname(__file__), "corpus", "png")
os.makedirs(out, exist_ok=True)

def chunk(tag, data):
    c = struct.pack(">I", len(data)) + tag + data
    return c + struct.pack(">I", zlib.crc32(tag + data) & 0xffffffff)

CHANNELS = {0: 1, 2: 3, 3: 1, 4: 2, 6: 4}

def sample(x, y, c, depth):
    top = (1 << depth) - 1
    return ((x * 37 + y * 11 + c * 71) * 2654435761 >> 7) % (top + 1)

def pack_row(vals, depth):
    if depth == 8:
        return bytes(vals)
    if depth == 16:
        return b"".join(struct.pack(">H", v) for v in vals)
    bits, acc, n, row = 0, 0, 0, bytearray()
    for v in vals:
        acc = (acc << depth) | v
        n += depth
        if n == 8:
            row.append(acc); acc = 0; n = 0
    if n:
        row.append(acc << (8 - n))
    return bytes(row)

ADAM7 = [(0, 0, 8, 8), (4, 0, 8, 8), (0, 4, 4, 8), (2, 0, 4, 4), (0, 2, 2, 4), (1, 0, 2, 2), (0, 1, 1, 2)]

def png(w, h, ctype, depth, interlace=False, plte=None, trns=None, filt=0):
    ch = CHANNELS[ctype]
    raw = bytearray()
    passes = ADAM7 if interlace else [(0, 0, 1, 1)]
    for x0, y0, dx, dy in passes:
        xs = list(range(x0, w, dx)); ys = list(range(y0, h, dy))
        if not xs or not ys:
            continue
        for y in ys:
            vals = []
            for x in xs:
                for c in range(ch):
                    vals.append(sample(x, y, c, depth) % (len(plte) // 3 if plte else 1 << 16))
            raw += bytes([filt]) + pack_row(vals, depth)
    ihdr = struct.pack(">IIBBBBB", w, h, depth, ctype, 0, 0, 1 if interlace else 0)
    data = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr)
    if plte:
        data += chunk(b"PLTE", plte)
    if trns:
        data += chunk(b"tRNS", trns)
    data += chunk(b"IDAT", zlib.compress(bytes(raw), 9)) + chunk(b"IEND", b"")
    return data

palette = bytes(range(0, 48))  # 16 entries
seeds = {
    "rgb8-8x8.png": png(8, 8, 2, 8),
    "rgb16-5x3.png": png(5, 3, 2, 16),
    "rgba8-7x4.png": png(7, 4, 6, 8),
    "rgba16-3x3.png": png(3, 3, 6, 16),
    "grey1-9x2.png": png(9, 2, 0, 1),
    "grey2-5x5.png": png(5, 5, 0, 2),
    "grey4-3x7.png": png(3, 7, 0, 4),
    "grey8-4x4.png": png(4, 4, 0, 8),
    "grey16-2x2.png": png(2, 2, 0, 16),
    "greyalpha8-4x3.png": png(4, 3, 4, 8),
    "palette4-6x6.png": png(6, 6, 3, 4, plte=palette),
    "palette8-trns-4x4.png": png(4, 4, 3, 8, plte=palette, trns=bytes([0, 128, 255])),
    "rgb8-interlaced-9x9.png": png(9, 9, 2, 8, interlace=True),
    "grey1-interlaced-11x5.png": png(11, 5, 0, 1, interlace=True),
    "rgb8-1x1.png": png(1, 1, 2, 8),
    "rgb8-wide-40x1.png": png(40, 1, 2, 8),
}
good = seeds["rgb8-8x8.png"]
seeds["damaged-truncated.png"] = good[: len(good) // 2]
seeds["damaged-bad-crc.png"] = good[:-5] + bytes([good[-5] ^ 0xFF]) + good[-4:]
seeds["damaged-huge-header.png"] = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", 100000, 100000, 8, 2, 0, 0, 0)) + chunk(b"IEND", b"")
# Past the image limit with an IDAT, so that the limit (not a missing IDAT)
# is what refuses it: 20000x20000 and 16384x16385.
for w, h in ((20000, 20000), (16384, 16385)):
    seeds[f"limit-{w}x{h}.png"] = (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0))
                                   + chunk(b"IDAT", zlib.compress(b"\0" * 64)) + chunk(b"IEND", b""))
seeds["damaged-signature-only.png"] = b"\x89PNG\r\n\x1a\n"
for name, data in seeds.items():
    with open(os.path.join(out, name), "wb") as f:
        f.write(data)
print(f"wrote {len(seeds)} seeds to {out}")
