#!/usr/bin/env python3
"""An animation made in numpy, encoded raw, PVTC and E-PVTC, step 1 rendered through OpenGL, the CPU
reference and the ideal renderer, and the per-step PSNR of PVTC and E-PVTC, in one matplotlib figure.

Usage: PYTHONPATH=build/python /usr/bin/python3 examples/animation_figure.py [OUTPUT.png]
(default out/python-example.png). docs/python.md shows the figure and explains it.
"""
import sys
import tempfile
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt
import numpy as np

import pvtc


def smoke_ring(steps=9, n=64):
    """A ring of smoke that rises, widens and turns: float32 (T, Z, Y, X), values in arbitrary units."""
    z, y, x = np.meshgrid(*(np.linspace(-1, 1, n, dtype=np.float32),) * 3, indexing="ij")
    frames = []
    for t in range(steps):
        a = 0.25 * t  # the ring tilts as it rises
        xr, zr = x * np.cos(a) - z * np.sin(a), x * np.sin(a) + z * np.cos(a)
        r = np.sqrt(xr**2 + (y + 0.25 - 0.06 * t) ** 2)
        radius = 0.45 + 0.03 * t
        tube = np.exp(-((r - radius) ** 2 + zr**2) / 0.02)
        swirl = 0.5 + 0.5 * np.sin(8 * np.arctan2(y + 0.25 - 0.06 * t, xr) + t)  # lumps along the ring
        frames.append(tube * (0.6 + 0.4 * swirl) * 3.0)
    return np.stack(frames).astype(np.float32)


def main():
    out = Path(sys.argv[1] if len(sys.argv) > 1 else "out/python-example.png")
    out.parent.mkdir(parents=True, exist_ok=True)
    data = smoke_ring()
    work = Path(tempfile.mkdtemp(prefix="pvtc-example-"))
    files = {fmt: pvtc.encode(data, work / f"ring-{fmt}.pvtc", format=fmt, lzo="fast") for fmt in
             ("raw", "pvtc", "epvtc")}
    for fmt, c in files.items():
        info = c.info
        print(f"{fmt:6s} {info['file_bytes']:9d} bytes, {info['totals']['overall_ratio']:.2f}:1")

    view = dict(step=1, rotate=(-20, 50, 0), size=(256, 256), scale=1.3, tf="fire")
    frames = {
        "GL, raw": pvtc.render(files["raw"], renderer="gl", **view),
        "GL, PVTC": pvtc.render(files["pvtc"], renderer="gl", **view),
        "GL, E-PVTC": pvtc.render(files["epvtc"], renderer="gl", **view),
        "reference, E-PVTC": pvtc.render(files["epvtc"], renderer="reference", **view),
        "ideal (float data)": pvtc.render(files["epvtc"], renderer="ideal", original=data, **view),
    }
    same = pvtc.compare(frames["GL, E-PVTC"], frames["reference, E-PVTC"])
    print(f"GL against the reference (E-PVTC): {same['verdict']}, max error {same['max_error']['value']} LSB")
    quality = {fmt: pvtc.quality(files[fmt], data) for fmt in ("pvtc", "epvtc")}

    fig = plt.figure(figsize=(15, 6.4), layout="constrained")
    grid = fig.add_gridspec(2, len(frames), height_ratios=[1.25, 1])
    ideal = frames["ideal (float data)"]
    for i, (title, img) in enumerate(frames.items()):
        ax = fig.add_subplot(grid[0, i])
        ax.imshow(img[..., :3], interpolation="nearest")  # premultiplied colour over black
        psnr = pvtc.compare(ideal, img)["psnr"]
        ax.set_title(title + ("\n(the PSNRs' reference)" if psnr is None else f"\nimage PSNR {psnr:.1f} dB vs ideal"),
                     fontsize=9)
        ax.set_axis_off()
    ax = fig.add_subplot(grid[1, :])
    for fmt, label in (("pvtc", "PVTC"), ("epvtc", "E-PVTC")):
        steps = quality[fmt]["steps"]
        ax.plot([s["step"] for s in steps], [s["psnr"] for s in steps], "o-", label=label)
    ax.set_xlabel("time step (PVTC holds steps 3g, 3g+1, 3g+2 in R, G, B of group g)")
    ax.set_ylabel("voxel PSNR (dB)")
    ax.set_title("per-step voxel PSNR against the 8-bit original", fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.suptitle(f"pvtc from Python: a {data.shape[0]}-step {data.shape[3]}³ float animation, step 1 "
                 f"(GL = reference: {same['verdict']})")
    fig.savefig(out, dpi=90)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
