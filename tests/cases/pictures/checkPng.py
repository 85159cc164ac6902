#!/usr/bin/env python3
"""checkPng.py PNG: is bin/ipeRender's picture of deposits drawn, or blank?
Standard library only (zlib, struct): reads an 8-bit RGB or RGBA PNG and
counts its pixels by class:
  - wall: grey (max - min channel <= 24), neither white nor black, at least
    1 % of the picture (the semi-transparent wall over the white background);
  - per particle type k: the hue of bin/ipeRender.py's PALETTE[k] within 15
    degrees, saturation >= 0.35, value >= 0.2 (glyphs shaded by the lights),
    outside the legend's strip (the right 15 % of the picture, where the
    legend shows every type's colour whether or not a deposit is drawn) and
    the orientation axes' corner (left 15 %, bottom 25 %: red, green and
    yellow arrows);
  - distinct colours in all.
Passes (exit 0) when the wall is there, at least 100 pixels have one type's
colour, and there are at least 50 distinct colours; prints the counts."""
import colorsys
import struct
import sys
import zlib

PALETTE = [(0.894, 0.102, 0.110), (0.216, 0.494, 0.722), (0.302, 0.686, 0.290),
           (0.596, 0.306, 0.639), (1.000, 0.498, 0.000), (0.651, 0.337, 0.157)]


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        raise ValueError("%s: not a PNG" % path)
    i, idat, w = 8, b"", None
    while i < len(data):
        n, kind = struct.unpack(">I4s", data[i:i + 8])
        body = data[i + 8:i + 8 + n]
        if kind == b"IHDR":
            w, h, depth, ctype, _, _, interlace = struct.unpack(">IIBBBBB", body)
            if depth != 8 or ctype not in (2, 6) or interlace:
                raise ValueError("%s: depth %d, colour type %d, interlace %d: only 8-bit RGB(A)"
                                 % (path, depth, ctype, interlace))
            bpp = 3 if ctype == 2 else 4
        elif kind == b"IDAT":
            idat += body
        i += 12 + n
    raw = zlib.decompress(idat)
    stride = w * bpp
    rows, prev, k = [], bytearray(stride), 0
    for _ in range(h):
        f, line = raw[k], bytearray(raw[k + 1:k + 1 + stride])
        k += 1 + stride
        for x in range(stride):
            a = line[x - bpp] if x >= bpp else 0
            b = prev[x]
            c = prev[x - bpp] if x >= bpp else 0
            if f == 1:
                line[x] = (line[x] + a) & 255
            elif f == 2:
                line[x] = (line[x] + b) & 255
            elif f == 3:
                line[x] = (line[x] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[x] = (line[x] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append([tuple(line[x:x + 3]) for x in range(0, stride, bpp)])
        prev = line
    return w, h, rows


def main(path):
    w, h, rows = read_png(path)
    hues = [colorsys.rgb_to_hsv(*c)[0] for c in PALETTE]
    colours, wall, types = set(), 0, [0] * len(PALETTE)
    for y, row in enumerate(rows):
        for x, (r, g, b) in enumerate(row):
            colours.add((r, g, b))
            hi, lo = max(r, g, b), min(r, g, b)
            if hi - lo <= 24 and 40 < hi < 250:
                wall += 1
                continue
            if x >= 0.85 * w or (x < 0.15 * w and y >= 0.75 * h):
                continue
            hh, s, v = colorsys.rgb_to_hsv(r / 255, g / 255, b / 255)
            if s < 0.35 or v < 0.2:
                continue
            for k, hk in enumerate(hues):
                d = abs(hh - hk)
                if min(d, 1 - d) * 360 <= 15:
                    types[k] += 1
                    break
    n = w * h
    ok_wall = wall >= 0.01 * n
    ok_type = max(types) >= 100
    ok_colours = len(colours) >= 50
    print("%s: %dx%d, %d distinct colours, wall %d pixels (%.1f %%), type colours %s"
          % (path, w, h, len(colours), wall, 100.0 * wall / n,
             " ".join("%d:%d" % (k, c) for k, c in enumerate(types))))
    for ok, what in ((ok_wall, "wall >= 1 % of the pixels"),
                     (ok_type, "one type's colour in >= 100 pixels"),
                     (ok_colours, ">= 50 distinct colours")):
        print("%s %s" % ("PASS" if ok else "FAIL", what))
    return 0 if ok_wall and ok_type and ok_colours else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1]))
