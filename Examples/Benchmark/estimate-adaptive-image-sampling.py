#!/usr/bin/python3
"""What adaptive image-space sampling would buy, estimated from images already rendered.

The scheme (not built; docs/performance.md, "Issue #19, fourth session"): march the rays of
every other pixel in x and y (a quarter), then give each other pixel the mean of the one, two
or four marched pixels around it where their colours lie within tau levels of each other
(largest difference over the channels), and march it where they do not.

Simulated on a full-resolution image of ours: the marched pixels keep their values, the
interpolated ones take the mean of their neighbours', rounded to 8 bits. Prints, for each
tau, the RMSE against the reference (8-bit levels, as the benchmark's) and the share of the
pixels that hold volume (any channel above 0) that would still be marched.

Usage: estimate-adaptive-image-sampling.py REFERENCE.png IMAGE.png [IMAGE.png ...]
(the PNGs of raymarch-benchmark --keep-images; /usr/bin/python3 has numpy and PIL).
"""
import sys

import numpy as np
from PIL import Image


def load(path):
    return np.asarray(Image.open(path).convert("RGB")).astype(np.float64)


def rmse(a, b):
    return float(np.sqrt(((a - b) ** 2).mean()))


def estimate(reference, image, taus):
    height, width, _ = image.shape
    ys, xs = np.mgrid[0:height, 0:width]
    # The marched neighbours of each pixel: itself where x and y are even, else the even
    # pixels on either side along each odd coordinate (clamped at the far edge).
    y0, x0 = ys - ys % 2, xs - xs % 2
    y1 = np.minimum(y0 + 2 * (ys % 2), height - 1)
    x1 = np.minimum(x0 + 2 * (xs % 2), width - 1)
    corners = np.stack([image[y0, x0], image[y0, x1], image[y1, x0], image[y1, x1]])
    spread = (corners.max(axis=0) - corners.min(axis=0)).max(axis=-1)
    mean = np.round(corners.mean(axis=0))
    marched = (ys % 2 == 0) & (xs % 2 == 0)
    volume = image.max(axis=-1) > 0
    rows = []
    for tau in taus:
        interpolated = (spread <= tau) & ~marched
        result = np.where(interpolated[..., None], mean, image)
        share = ((~interpolated) & volume).sum() / max(1, volume.sum())
        rows.append((tau, rmse(result, reference), share))
    return rows


def main(argv):
    if len(argv) < 3:
        print(__doc__.strip(), file=sys.stderr)
        return 2
    reference = load(argv[1])
    for path in argv[2:]:
        image = load(path)
        if image.shape != reference.shape:
            print(f"{path}: not the reference's size", file=sys.stderr)
            return 1
        cells = [f"tau {tau:g}: RMSE {e:.3f}, {share:.2f} marched"
                 for tau, e, share in estimate(reference, image, [0, 1, 2, 4, 8, 16])]
        print(f"{path}: as rendered RMSE {rmse(image, reference):.3f}; " + "; ".join(cells))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
