#!/usr/bin/env python3
"""pvtc.encode and pvtc.render from Python against the same work through the C++ libraries
(bench/python_peer_bench.cpp), in the same run, interleaved round by round; for docs/python.md.

Usage: PYTHONPATH=build/python /usr/bin/python3 bench/python.py [BUILD_DIR] [--rounds R] [--repeat N]
Prints the machine, then per operation the median milliseconds of each side (wall clock, and CPU time of the
whole process, every thread, which a loaded machine disturbs less) and the ratio Python / C++ (median of the
per-round ratios of medians), as a Markdown table.
"""
import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import pvtc


def volume(steps, n):
    """A smooth moving blob with a little noise, uint8 (T, Z, Y, X)."""
    rng = np.random.default_rng(1)
    t, k, j, i = np.meshgrid(np.arange(steps), np.arange(n), np.arange(n), np.arange(n), indexing="ij")
    d2 = (i - n / 2 - t) ** 2 + (j - n / 2) ** 2 + (k - n / 2) ** 2
    v = 220 * np.exp(-d2 / (0.15 * n * n)) + 25 * rng.random(d2.shape)
    return np.clip(np.rint(v), 0, 255).astype(np.uint8)


def write_nrrd(path, data):
    t, z, y, x = data.shape
    header = f"NRRD0004\ntype: uint8\ndimension: 4\nsizes: {x} {y} {z} {t}\nencoding: raw\n\n"
    Path(path).write_bytes(header.encode() + data.tobytes())


def timed(call, repeat):
    """Per call: wall and process CPU milliseconds (every thread of the process, as the peer measures)."""
    ms, cpu = [], []
    for _ in range(repeat):
        t0, c0 = time.perf_counter(), time.process_time()
        call()
        cpu.append((time.process_time() - c0) * 1000)
        ms.append((time.perf_counter() - t0) * 1000)
    return ms, cpu


def peer(binary, *args):
    out = json.loads(subprocess.run([binary, *map(str, args)], check=True, capture_output=True, text=True).stdout)
    return out["ms"], out["cpu_ms"]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("build", nargs="?", default="build")
    ap.add_argument("--rounds", type=int, default=8)
    ap.add_argument("--repeat", type=int, default=3)
    ap.add_argument("--size", type=int, default=48, help="volume edge in voxels")
    ap.add_argument("--image", default="256x256")
    a = ap.parse_args()
    binary = str(Path(a.build) / "bench" / "python_peer_bench")
    w, h = map(int, a.image.split("x"))
    d = Path(tempfile.mkdtemp(prefix="pvtc-python-bench-"))
    data = volume(6, a.size)
    write_nrrd(d / "in.nrrd", data)
    c = pvtc.encode(data, d / "scene.pvtc", format="epvtc")

    ops = {
        "encode epvtc high": (
            lambda: pvtc.encode(data, d / "py.pvtc", format="epvtc", quality="high"),
            ("encode", d / "in.nrrd", d / "cpp.pvtc", "--format", "epvtc", "--quality", "high")),
        "render gl": (
            lambda: pvtc.render(c, 1, renderer="gl", size=(w, h)),
            ("render", d / "scene.pvtc", "--renderer", "gl", "--step", 1, "--size", a.image)),
        "render reference": (
            lambda: pvtc.render(c, 1, renderer="reference", size=(w, h)),
            ("render", d / "scene.pvtc", "--renderer", "reference", "--step", 1, "--size", a.image)),
    }
    print(f"machine: {os.cpu_count()} cores, {platform.processor() or platform.machine()}, {platform.release()}; "
          f"Python {platform.python_version()}, numpy {np.__version__}")
    print(f"data: {data.shape} uint8 (T, Z, Y, X); image {a.image}; {a.rounds} rounds of {a.repeat} calls a side; "
          f"load average {os.getloadavg()[0]:.1f}")
    rows = []
    for name, (py_call, cpp_args) in ops.items():
        py_call()  # warm-up: page cache, shader cache, TBB threads
        peer(binary, *cpp_args, "--repeat", 1)
        wall, cpu = {"py": [], "cpp": [], "ratio": []}, {"py": [], "cpp": [], "ratio": []}
        for r in range(a.rounds):
            # Alternate which side goes first, so a drift in the machine's load favours neither.
            sides = [("py", lambda: timed(py_call, a.repeat)),
                     ("cpp", lambda: peer(binary, *cpp_args, "--repeat", a.repeat))]
            got = dict((k, f()) for k, f in (sides if r % 2 == 0 else sides[::-1]))
            for fig, i in ((wall, 0), (cpu, 1)):
                p, q = statistics.median(got["py"][i]), statistics.median(got["cpp"][i])
                fig["py"].append(p), fig["cpp"].append(q), fig["ratio"].append(p / q)
        for label, fig in (("wall", wall), ("CPU", cpu)):
            rows.append((f"{name} ({label})", statistics.median(fig["py"]), statistics.median(fig["cpp"]),
                         statistics.median(fig["ratio"]), min(fig["ratio"]), max(fig["ratio"])))
    assert (d / "py.pvtc").read_bytes() == (d / "cpp.pvtc").read_bytes(), "the two sides wrote different files"
    print("\n| operation | Python ms | C++ ms | Python / C++ (median, min..max of rounds) |")
    print("|---|---:|---:|---|")
    for name, p, q, r, lo, hi in rows:
        print(f"| {name} | {p:.1f} | {q:.1f} | {r:.3f} ({lo:.3f}..{hi:.3f}) |")


if __name__ == "__main__":
    sys.exit(main())
