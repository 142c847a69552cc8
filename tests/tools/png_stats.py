#!/usr/bin/env python3
"""Mean and standard deviation of the luminance of a PNG (8-bit RGB/RGBA, not interlaced) inside a
box given as fractions of the image: png_stats.py FILE [X0 Y0 X1 Y1]. Prints "mean std" (0-255).
Standard library only: the browser tests use it on chromium's screenshots."""
import struct
import sys
import zlib


def read_png(path):
    data = open(path, "rb").read()
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        sys.exit(f"{path}: not a PNG")
    pos, idat, width = 8, b"", None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        chunk = data[pos + 8:pos + 8 + length]
        pos += 12 + length
        if kind == b"IHDR":
            width, height, depth, colour, _, _, interlace = struct.unpack(">IIBBBBB", chunk)
            if depth != 8 or colour not in (2, 6) or interlace:
                sys.exit(f"{path}: only 8-bit RGB/RGBA, not interlaced")
            bpp = 3 if colour == 2 else 4
        elif kind == b"IDAT":
            idat += chunk
        elif kind == b"IEND":
            break
    raw = zlib.decompress(idat)
    stride = width * bpp
    rows, prev = [], bytearray(stride)
    for y in range(height):
        f = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for i in range(stride):
            a = line[i - bpp] if i >= bpp else 0
            b = prev[i]
            c = prev[i - bpp] if i >= bpp else 0
            if f == 1:
                line[i] = (line[i] + a) & 255
            elif f == 2:
                line[i] = (line[i] + b) & 255
            elif f == 3:
                line[i] = (line[i] + (a + b) // 2) & 255
            elif f == 4:
                p = a + b - c
                pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                line[i] = (line[i] + (a if pa <= pb and pa <= pc else b if pb <= pc else c)) & 255
        rows.append(line)
        prev = line
    return width, height, bpp, rows


def main():
    path = sys.argv[1]
    box = [float(v) for v in sys.argv[2:6]] if len(sys.argv) >= 6 else [0, 0, 1, 1]
    w, h, bpp, rows = read_png(path)
    x0, y0, x1, y1 = int(box[0] * w), int(box[1] * h), int(box[2] * w), int(box[3] * h)
    n, s, s2 = 0, 0.0, 0.0
    for y in range(y0, y1, 2):      # every other pixel: plenty for a variance
        line = rows[y]
        for x in range(x0, x1, 2):
            r, g, b = line[x * bpp], line[x * bpp + 1], line[x * bpp + 2]
            v = 0.299 * r + 0.587 * g + 0.114 * b
            n += 1
            s += v
            s2 += v * v
    mean = s / n
    print(f"{mean:.3f} {max(0.0, s2 / n - mean * mean) ** 0.5:.3f}")


main()
