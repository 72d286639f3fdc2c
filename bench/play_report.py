#!/usr/bin/python3
"""Turns the JSON statistics of bench/play.sh into docs/bench-player.md (tables) and a PNG plot of the
per-stage breakdown per frame, in the manner of the thesis's figures.

Usage: /usr/bin/python3 bench/play_report.py RESULTS_DIR OUT.md OUT.png
Needs Debian's python3-matplotlib (scripts/packages.txt)."""
import glob
import json
import os
import re
import statistics
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FORMATS = ["raw", "pvtc", "epvtc"]
LZO = ["none", "fast"]
PIPES = ["serial", "threaded"]
IOS = ["cached", "direct"]
TARGETS = {"pvtc": 5.0, "epvtc": 2.5}  # issue 7: per-step data path, cold cache, no LZO, over raw
SIZES = {"vortex": "128³", "jet": "104×129×129", "vortex256": "256³ (vortex upscale)"}


def load(path):
    with open(path) as f:
        return json.load(f)


def machine(results):
    out = {}
    with open(os.path.join(results, "machine.txt")) as f:
        for line in f:
            k, _, v = line.rstrip("\n").partition("=")
            out[k] = v
    return out


def datasets(results, kind):
    names = set()
    for p in glob.glob(os.path.join(results, f"{kind}-*.json")):
        names.add(os.path.basename(p).split("-")[1])
    return [d for d in SIZES if d in names]


def frames_table(results, lines):
    lines += ["| data | format | LZO | pipeline | steps | viewport | slices | fps mean | fps median | fps worst |"
              " load | wait | upload | render | frame | slowest | efficiency |",
              "|---|---|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|"]
    for d in datasets(results, "frames"):
        for f in FORMATS:
            for l in LZO:
                for p in PIPES:
                    path = os.path.join(results, f"frames-{d}-{f}-{l}-{p}.json")
                    if not os.path.exists(path):
                        continue
                    s = load(path)
                    t = s["per_frame_ms"]
                    lines.append(
                        f"| {d} | {f} | {l} | {p} | {s['steps']} | {s['viewport'][0]}×{s['viewport'][1]} | "
                        f"{s['slices']} | {s['fps']['mean']:.2f} | {s['fps']['median']:.2f} | {s['fps']['worst']:.2f} | "
                        f"{t['load']:.2f} | {t['wait']:.2f} | {t['upload']:.2f} | {t['render']:.1f} | {t['frame']:.1f} | "
                        f"{s['slowest_stage']} | {s['pipeline_efficiency']:.2f} |")


def path_medians(results):
    """(dataset, format, lzo, pipeline, io) -> (median ms per step, the median run's statistics, runs,
    median ms per step with the staging set-up before the first frame counted in)."""
    runs = {}
    for p in glob.glob(os.path.join(results, "path-*.json")):
        m = re.match(r"path-(\w+)-(\w+)-(\w+)-(\w+)-(\w+)-(\d+)\.json", os.path.basename(p))
        if m:
            s = load(p)
            runs.setdefault(m.groups()[:5], []).append((s["total_ms"] / s["steps"], s))
    out = {}
    for k, v in runs.items():
        v.sort(key=lambda r: r[0])  # the lower median for an even count
        set_up = statistics.median_low((s["prepare_ms"] + s["total_ms"]) / s["steps"] for _, s in v)
        out[k] = (*v[(len(v) - 1) // 2], len(v), set_up)
    return out


def targets_table(med, lines):
    """The issue's must-show: PVTC and E-PVTC over raw, no LZO, per data set, pipeline and read path; and
    the same ratios with the staging set-up before the first frame (prepare_ms) counted in."""
    lines += ["| data | pipeline | reads | raw ms/step | PVTC ms/step | PVTC ÷ raw (target 5×) | E-PVTC ms/step |"
              " E-PVTC ÷ raw (target 2.5×) | with set-up: PVTC ÷ raw | E-PVTC ÷ raw |",
              "|---|---|---|---:|---:|---:|---:|---:|---:|---:|"]
    for d in SIZES:
        for p in PIPES:
            for io in IOS:
                if (d, "raw", "none", p, io) not in med:
                    continue
                raw = med[(d, "raw", "none", p, io)][0]
                row = f"| {d} | {p} | {io} | {raw:.3f} |"
                for f in ["pvtc", "epvtc"]:
                    ms = med.get((d, f, "none", p, io), (float("nan"),))[0]
                    verdict = "met" if raw / ms >= TARGETS[f] else "missed"
                    row += f" {ms:.3f} | {raw / ms:.2f}× ({verdict}) |"
                nan = (float("nan"),) * 4
                raw_set_up = med[(d, "raw", "none", p, io)][3]
                for f in ["pvtc", "epvtc"]:
                    row += f" {raw_set_up / med.get((d, f, 'none', p, io), nan)[3]:.2f}× |"
                lines.append(row)


def path_table(results, lines):
    med = path_medians(results)
    lines += ["| data | steps | pipeline | reads | format | LZO | MiB per step read | read ms/group |"
              " decompress ms/group | upload ms/group | ms per step (median) | runs | speed-up vs raw, same LZO |"
              " vs raw without LZO |",
              "|---|---:|---|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for d in datasets(results, "path"):
        for p in PIPES:
            for io in IOS:
                for f in FORMATS:
                    for l in LZO:
                        if (d, f, l, p, io) not in med:
                            continue
                        ms, s, n, _ = med[(d, f, l, p, io)]
                        raw_same = med.get((d, "raw", l, p, io), (float("nan"),))[0]
                        raw_none = med.get((d, "raw", "none", p, io), (float("nan"),))[0]
                        upload = s["per_frame_ms"]["upload"] * s["frames"] / max(s["uploads"], 1)
                        mib = s["stored_bytes"] / s["steps"] / 2**20
                        lines.append(
                            f"| {d} | {s['steps']} | {p} | {io} | {f} | {l} | {mib:.2f} | "
                            f"{s['per_upload_ms']['read']:.2f} | {s['per_upload_ms']['decompress']:.2f} | "
                            f"{upload:.2f} | {ms:.3f} | {n} | {raw_same / ms:.2f}× | {raw_none / ms:.2f}× |")
    return med


def rss_table(results, lines):
    lines += ["| format | steps T | RSS T (MiB) | RSS 4T (MiB) | 4T ÷ T | peak staging T / 4T (MiB) |",
              "|---|---:|---:|---:|---:|---:|"]
    for f in ["raw", "pvtc"]:
        try:
            kb = {}
            for n in ["T", "4T"]:
                text = open(os.path.join(results, f"rss-{f}-{n}.time")).read()
                kb[n] = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", text).group(1))
            s1, s4 = load(os.path.join(results, f"rss-{f}-T.json")), load(os.path.join(results, f"rss-{f}-4T.json"))
        except (OSError, AttributeError):
            continue
        lines.append(f"| {f} | {s1['steps']} | {kb['T'] / 1024:.1f} | {kb['4T'] / 1024:.1f} | {kb['4T'] / kb['T']:.3f} | "
                     f"{s1['peak_staging_bytes'] / 2**20:.1f} / {s4['peak_staging_bytes'] / 2**20:.1f} |")


def plot(results, med, out_png):
    """Two panels per data set: per-frame stages of the frame runs (threaded, the thesis's figures) and the
    data path per step (load and upload only)."""
    sets = datasets(results, "frames") or datasets(results, "path")
    fig, axes = plt.subplots(2, len(sets), figsize=(4.2 * len(sets), 7.5), squeeze=False)
    colours = {"load": "#4c72b0", "upload": "#dd8452", "render": "#55a868"}
    for i, d in enumerate(sets):
        labels, stages = [], {k: [] for k in colours}
        for f in FORMATS:
            for l in LZO:
                path = os.path.join(results, f"frames-{d}-{f}-{l}-threaded.json")
                if os.path.exists(path):
                    t = load(path)["per_frame_ms"]
                    labels.append(f"{f}\n{'LZO' if l == 'fast' else '—'}")
                    stages["load"].append(t["wait"])   # what the GL thread waited for the loaders
                    stages["upload"].append(t["upload"])
                    stages["render"].append(t["render"])
        ax = axes[0][i]
        bottom = [0.0] * len(labels)
        for k, c in colours.items():
            ax.bar(labels, stages[k], bottom=bottom, color=c, label=k if k != "load" else "load (wait)")
            bottom = [b + v for b, v in zip(bottom, stages[k])]
        ax.set_title(f"{SIZES[d]}: frame, threaded")
        ax.set_ylabel("ms per frame")
        if i == 0:
            ax.legend(fontsize=8)
        ax = axes[1][i]
        labels, load_ms, up_ms = [], [], []
        for f in FORMATS:
            for l in LZO:
                if (d, f, l, "threaded", "direct") in med:
                    ms, s, _, _ = med[(d, f, l, "threaded", "direct")]
                    up = s["per_frame_ms"]["upload"] * s["frames"] / s["steps"]
                    labels.append(f"{f}\n{'LZO' if l == 'fast' else '—'}")
                    up_ms.append(up)
                    load_ms.append(max(ms - up, 0.0))
        ax.bar(labels, load_ms, color=colours["load"], label="load (read + LZO), not hidden")
        ax.bar(labels, up_ms, bottom=load_ms, color=colours["upload"], label="upload")
        ax.set_title(f"{d}: data path per step, direct reads")
        ax.set_ylabel("ms per step")
        if i == 0:
            ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    results, out_md, out_png = sys.argv[1:]
    m = machine(results)
    lines = ["# Player benchmark (bench/play.sh)", "",
             f"Machine: {m.get('cpus')}-core {m.get('cpu')}, {m.get('renderer')}; {m.get('date')}.",
             f"Command: `{m.get('command')}`, then `/usr/bin/python3 bench/play_report.py RESULTS "
             f"{out_md} {out_png}`. Load average after the run: {m.get('load_after', '?')}.", "",
             "Frame timings are one run each, data-path timings the median of several runs, all on a shared VM:",
             "compare ratios within a table, not single rows across runs.",
             "", f"![per-stage breakdown]({os.path.basename(out_png)})", "",
             "## Frames (cold cache, slices = the volume's diagonal)", "",
             "`pvtc play FILE --size V --cache cold --pipeline P --json s.json`; per-frame means in ms. load = read +",
             "decompress per frame; wait = how long the GL thread waited for the loaders; efficiency = slowest",
             "stage ÷ frame time.", ""]
    frames_table(results, lines)
    lines += ["", "## The data path alone (cold cache): load + upload per step", "",
              "`pvtc play FILE --no-render --cache cold --io IO --pipeline P --json s.json`; the median run of",
              "total ÷ T. Reads: cached = through the page cache after posix_fadvise(DONTNEED); direct = O_DIRECT.",
              "The runs of one pipeline and read path take the formats in turn.", ""]
    body = []
    med = path_table(results, body)
    lines += ["Against the targets (no LZO):", ""]
    targets_table(med, lines)
    lines += ["", "Every run:", ""] + body
    lines += ["", "## Peak resident memory, T against 4T steps (vortex 128³, LZO fast)", "",
              "`/usr/bin/time -v pvtc play FILE --size 64x64 --slices 32` (threaded, 2 loaders, ring of 4).", ""]
    rss_table(results, lines)
    readme = os.path.join(results, "reading.md")
    if os.path.exists(readme):
        lines += ["", open(readme).read().rstrip()]
    with open(out_md + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(out_md + ".tmp", out_md)
    plot(results, med, out_png)
    print(f"wrote {out_md} and {out_png}")


if __name__ == "__main__":
    main()
