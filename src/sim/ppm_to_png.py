#!/usr/bin/env python3
"""ppm_to_png.py IN.ppm OUT.png

Converts a binary PPM (P6, 8-bit) image, as pedi::sim::writePpm writes it, to PNG, pixel for
pixel (numpy and matplotlib)."""
import sys

import numpy as np

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_ppm(path):
    with open(path, "rb") as fh:
        data = fh.read()
    fields, pos = [], 0
    while len(fields) < 4:  # magic, width, height, maxval; '#' comments allowed between them
        while data[pos : pos + 1].isspace():
            pos += 1
        if data[pos : pos + 1] == b"#":
            pos = data.index(b"\n", pos) + 1
            continue
        end = pos
        while not data[end : end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    if fields[0] != b"P6" or int(fields[3]) != 255:
        raise SystemExit(f"{path}: not an 8-bit binary PPM")
    width, height = int(fields[1]), int(fields[2])
    pixels = np.frombuffer(data, np.uint8, 3 * width * height, pos + 1)
    return pixels.reshape(height, width, 3)


src, dst = sys.argv[1], sys.argv[2]
plt.imsave(dst, read_ppm(src))
