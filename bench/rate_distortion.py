"""Helper of bench/rate_distortion.sh (plain Python, no numpy).

  rate_distortion.py pingpong IN.nrrd T OUT.nrrd T steps of an 8-bit animation of n steps played forward and
                                                 back (0, 1, .., n-1, n-2, .., 1, 0, ..): only its real frames
  rate_distortion.py row DATASET CODEC INFO.json QUALITY.json COMPARE.json SECONDS   one TSV line
  rate_distortion.py table RUNS.tsv...          the markdown tables and the issue's two comparisons
"""
import json
import math
import sys


def read_nrrd(path):
    data = open(path, "rb").read()
    head, _, body = data.partition(b"\n\n")
    fields = dict(line.split(": ", 1) for line in head.decode().splitlines()[1:] if ": " in line)
    if fields.get("encoding", "raw") != "raw" or fields["type"] not in ("uchar", "unsigned char", "uint8"):
        sys.exit(f"{path}: wants raw 8-bit NRRD, not {fields}")
    return [int(s) for s in fields["sizes"].split()], body


def pingpong(src, steps, dst):
    sizes, body = read_nrrd(src)
    if len(sizes) != 4 or sizes[3] < 2:
        sys.exit(f"{src}: wants a 4D NRRD of at least 2 steps, not sizes {sizes}")
    x, y, z, n = sizes
    per = x * y * z
    order = list(range(n)) + list(range(n - 2, 0, -1))  # 0 1 .. n-1 n-2 .. 1, then again
    out = b"".join(body[order[t % len(order)] * per:(order[t % len(order)] + 1) * per] for t in range(steps))
    head = (f"NRRD0004\ntype: uint8\ndimension: 4\nsizes: {x} {y} {z} {steps}\nkinds: space space space time\n"
            "encoding: raw\n\n")
    open(dst, "wb").write(head.encode() + out)


def fmt(v, digits=2):
    return "inf" if v is None or (isinstance(v, float) and math.isinf(v)) else f"{v:.{digits}f}"


def row(ds, codec, info, quality, compare, seconds):
    i, q = json.load(open(info)), json.load(open(quality))
    t = i["totals"]
    try:
        image = json.load(open(compare)).get("psnr")
    except (ValueError, OSError):
        image = None
    data_psnr = q["overall"]["psnr"]
    bits = 8 * t["decoded_bytes"] / t["voxel_bytes"]
    print("\t".join([ds, codec, i["format"], f"{bits:.3f}", fmt(data_psnr, 3),
                     fmt(image if image is None or image < 1e300 else None, 3), f"{float(seconds):.2f}"]))


def table(paths):
    lines = []
    for path in paths:
        lines += [l.rstrip("\n").split("\t") for l in open(path)][1:]
    seen = set()  # raw runs in every part: its first line counts
    lines = [l for l in lines if (l[0], l[1]) not in seen and not seen.add((l[0], l[1]))]
    by_ds = {}
    for ds, codec, format_, bits, dpsnr, ipsnr, secs in lines:
        by_ds.setdefault(ds, []).append((codec, format_, float(bits), dpsnr, ipsnr, float(secs)))
    for ds, rows in by_ds.items():
        print(f"\n### {ds}\n")
        print("| codec | format | bits/voxel/step | data PSNR dB | image PSNR dB | encode s |")
        print("|---|---|---|---|---|---|")
        for codec, format_, bits, dpsnr, ipsnr, secs in rows:
            print(f"| {codec} | {format_} | {bits:.3f} | {dpsnr} | {ipsnr} | {secs:.2f} |")
    print("\n### The issue's two comparisons (quality high; data PSNR)\n")
    print("| data set | astc 5x5/4 − PVTC high | its rate vs PVTC's | astc 4x4/3 − E-PVTC high | its rate vs E-PVTC's |")
    print("|---|---|---|---|---|")
    for ds, rows in by_ds.items():
        get = {r[0]: r for r in rows}
        cells = []
        for a, b in (("astc 5x5/4 high", "pvtc high"), ("astc 4x4/3 high", "epvtc high")):
            if a in get and b in get and get[a][3] != "inf" and get[b][3] != "inf":
                cells.append(f"{float(get[a][3]) - float(get[b][3]):+.2f} dB")
                cells.append(f"{get[a][2]:.3f} vs {get[b][2]:.3f}")
            else:
                cells += ["-", "-"]
        print(f"| {ds} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    cmd = sys.argv[1] if len(sys.argv) > 1 else ""
    if cmd == "pingpong":
        pingpong(sys.argv[2], int(sys.argv[3]), sys.argv[4])
    elif cmd == "row":
        row(*sys.argv[2:8])
    elif cmd == "table":
        table(sys.argv[2:])
    else:
        sys.exit(__doc__)
