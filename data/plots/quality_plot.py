#!/usr/bin/python3
"""The figure of `pvtc quality --plot OUT.png` (docs/codec.md, "Quality as a picture"): per-step PSNR of one
or more containers against one original, each step's point in the colour of the channel it is held in
(R, G, B: the G steps get 6-bit endpoints, SPEC §4), the groups of three steps shaded in turn, and below it
the flicker: per step the distance of its PSNR from the mean of its neighbours', whose RMS is the jitter
`pvtc quality` prints. One line per container, so formats compare on one figure.

Usage: /usr/bin/python3 quality_plot.py QUALITY.json OUT.png   (QUALITY.json: a list of `pvtc quality --json`
reports, or - for standard input, as pvtc quality --plot hands it). Needs Debian's python3-matplotlib."""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

CHANNEL_COLOURS = {"R": "#d62728", "G": "#2ca02c", "B": "#1f77b4"}
LINE_STYLES = ["-", "--", ":", "-."]


def label(report):
    name = report["file"].rsplit("/", 1)[-1]
    extra = f", CCC {report['ccc']}" if "ccc" in report else ""
    flick = report["flicker"]
    overall = report["overall"]["psnr"]
    psnr = "identical" if overall is None else f"{overall:.2f} dB overall"
    return (f"{name} ({report['format']}{extra}): {psnr}, "
            f"flicker σ {flick['psnr_stddev_db']:.2f} dB, jitter {flick['psnr_jitter_db']:.2f} dB")


def main():
    reports = json.load(sys.stdin if sys.argv[1] == "-" else open(sys.argv[1]))
    out = sys.argv[2]
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(10, 6.4), sharex=True,
                                      gridspec_kw={"height_ratios": [3, 1.4]})
    steps = max(len(r["steps"]) for r in reports)
    grouped = any("channel" in s for r in reports for s in r["steps"])
    if grouped:  # the groups of three steps, shaded every other one
        for g in range(0, steps, 3):
            if (g // 3) % 2 == 0:
                for ax in (top, bottom):
                    ax.axvspan(g - 0.5, g + 2.5, color="#f0f0f0", zorder=0, lw=0)
    for i, r in enumerate(reports):
        xs = [s["step"] for s in r["steps"]]
        ys = [s["psnr"] if s["psnr"] is not None else math.inf for s in r["steps"]]
        finite = [(x, y) for x, y in zip(xs, ys) if math.isfinite(y)]
        style = LINE_STYLES[i % len(LINE_STYLES)]
        top.plot([x for x, _ in finite], [y for _, y in finite], style, color="#555555", lw=1, zorder=2,
                 label=label(r))
        for s in r["steps"]:
            if s["psnr"] is None:
                continue
            top.plot(s["step"], s["psnr"], "o", ms=4, zorder=3,
                     color=CHANNEL_COLOURS.get(s.get("channel"), "#555555"))
        # Flicker: PSNR_t − (PSNR_t−1 + PSNR_t+1)/2 over the inner steps (its RMS is the jitter).
        second = [(xs[t], ys[t] - (ys[t - 1] + ys[t + 1]) / 2) for t in range(1, len(ys) - 1)
                  if all(math.isfinite(v) for v in ys[t - 1:t + 2])]
        bottom.plot([x for x, _ in second], [v for _, v in second], style, color="#555555", lw=1, zorder=2)
        for x, v in second:
            ch = r["steps"][x].get("channel")
            bottom.plot(x, v, "o", ms=3, zorder=3, color=CHANNEL_COLOURS.get(ch, "#555555"))
    # The legends above the plot, where no data is: the containers on the left, the channels on the right.
    containers = top.legend(fontsize=7.5, loc="lower left", bbox_to_anchor=(0, 1.01), frameon=False)
    if grouped:
        handles = [top.plot([], [], "o", color=c)[0] for c in CHANNEL_COLOURS.values()]
        top.add_artist(containers)
        top.legend(handles, [f"steps in {ch}" for ch in CHANNEL_COLOURS], fontsize=7.5, loc="lower right",
                   bbox_to_anchor=(1, 1.01), ncol=3, frameon=False,
                   title="groups of three steps shaded", title_fontsize=7.5)
    top.set_ylabel("PSNR against the original (dB)")
    top.grid(axis="y", alpha=0.3)
    bottom.axhline(0, color="#999999", lw=0.8)
    bottom.set_ylabel("flicker (dB)")
    bottom.set_xlabel("step")
    bottom.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main()
