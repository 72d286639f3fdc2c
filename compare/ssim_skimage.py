#!/usr/bin/python3
"""Reference SSIM for compare/'s tests: scikit-image's structural_similarity with the settings that
compare/ssim.h reproduces (Gaussian window, sigma 1.5 -> 11x11, population covariance, data range 255,
valid-window mean). Usage: ssim_skimage.py A.png B.png -> one line per channel "channel C SSIM", then
"mean SSIM". Exit 3 when scikit-image is missing."""
import sys

try:
    import numpy as np
    import skimage.io
    from skimage.metrics import structural_similarity
except ImportError as e:
    print(f"scikit-image is not importable ({e}); install the Debian package python3-skimage", file=sys.stderr)
    sys.exit(3)


def main(argv):
    if len(argv) != 3:
        print("usage: ssim_skimage.py A.png B.png", file=sys.stderr)
        return 2
    a = skimage.io.imread(argv[1])
    b = skimage.io.imread(argv[2])
    if a.ndim == 2:
        a, b = a[..., np.newaxis], b[..., np.newaxis]
    settings = dict(gaussian_weights=True, sigma=1.5, use_sample_covariance=False, data_range=255)
    for c in range(a.shape[2]):
        print(f"channel {c} {structural_similarity(a[..., c], b[..., c], **settings):.17g}")
    print(f"mean {structural_similarity(a, b, channel_axis=2, **settings):.17g}")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
