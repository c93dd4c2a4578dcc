#!/usr/bin/env python3
"""Writes spinner.png: a 96x96 ring whose light tail fades over three quarters of a turn, for <image> to spin."""
import math
import struct
import zlib

SIZE = 96
OUTER, INNER = 44.0, 34.0  # radii in pixels
SAMPLES = 4  # per axis, for smooth edges


def texel(x, y):
    covered, alpha = 0, 0.0
    for sy in range(SAMPLES):
        for sx in range(SAMPLES):
            dx = x + (sx + 0.5) / SAMPLES - SIZE / 2
            dy = y + (sy + 0.5) / SAMPLES - SIZE / 2
            if not INNER <= math.hypot(dx, dy) <= OUTER:
                continue
            # Clockwise from the top: the head at 0, fading to nothing three quarters of a turn behind it.
            behind = (math.atan2(dx, -dy) / (2 * math.pi)) % 1.0
            alpha += max(0.0, 1.0 - (1.0 - behind) / 0.75) ** 1.5
            covered += 1
    a = alpha / SAMPLES ** 2
    return (255, 236, 200, round(255 * a)) if covered else (255, 236, 200, 0)


def chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


rows = b"".join(b"\0" + bytes(c for x in range(SIZE) for c in texel(x, y)) for y in range(SIZE))
png = b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", struct.pack(">IIBBBBB", SIZE, SIZE, 8, 6, 0, 0, 0))
png += chunk(b"IDAT", zlib.compress(rows, 9)) + chunk(b"IEND", b"")
with open(__file__.replace("make_spinner.py", "spinner.png"), "wb") as out:
    out.write(png)
