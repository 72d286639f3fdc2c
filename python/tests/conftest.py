# Shared set-up of the pytest suite of the Python module (python/, docs/python.md): where the built tool is,
# small animations made in numpy, and the files the tool reads.
import json
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import pvtc

ROOT = Path(__file__).resolve().parents[2]
BUILD = Path(os.environ.get("PVTC_BUILD_DIR", ROOT / "build"))
CLI = os.environ.get("PVTC_CLI", str(BUILD / "cli" / "pvtc"))


def run_cli(*args, check=True):
    """Runs the built pvtc tool; returns the CompletedProcess (text)."""
    r = subprocess.run([CLI, *map(str, args)], capture_output=True, text=True)
    if check and r.returncode != 0:
        raise AssertionError(f"pvtc {' '.join(map(str, args))} exited {r.returncode}: {r.stderr}")
    return r


def cli_json(*args):
    return json.loads(run_cli(*args, "--json").stdout)


def animation(steps=4, z=6, y=10, x=13, dtype=np.uint8, seed=7):
    """A smooth moving blob plus noise, (T, Z, Y, X): odd sizes, so PVTC pads x and y and the last group."""
    rng = np.random.default_rng(seed)
    t, k, j, i = np.meshgrid(np.arange(steps), np.arange(z), np.arange(y), np.arange(x), indexing="ij")
    d2 = (i - x / 2 - t) ** 2 + (j - y / 2) ** 2 + (k - z / 2) ** 2
    v = 200 * np.exp(-d2 / (0.2 * (x * x + y * y))) + 20 * rng.random((steps, z, y, x))
    if np.issubdtype(dtype, np.integer):
        return np.clip(np.rint(v), 0, np.iinfo(dtype).max).astype(dtype)
    return (v / 7.0 - 3.0).astype(dtype)


def write_nrrd(path, data):
    """A raw-encoded NRRD of a (T, Z, Y, X) array, as simple as the format allows (the tool's input)."""
    types = {np.dtype(np.uint8): "uint8", np.dtype(np.float32): "float", np.dtype(np.uint16): "uint16"}
    t, z, y, x = data.shape
    header = (f"NRRD0004\ntype: {types[data.dtype]}\ndimension: 4\nsizes: {x} {y} {z} {t}\n"
              f"endian: little\nencoding: raw\n\n")
    Path(path).write_bytes(header.encode() + np.ascontiguousarray(data).astype(data.dtype.newbyteorder("<")).tobytes())


def nrrd_voxels(path, shape):
    """The voxels of a raw-encoded uint8 NRRD the tool wrote: the file's last bytes."""
    n = int(np.prod(shape))
    return np.frombuffer(Path(path).read_bytes()[-n:], dtype=np.uint8).reshape(shape)


@pytest.fixture
def anim():
    return animation()
