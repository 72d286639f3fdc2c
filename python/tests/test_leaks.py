# Reference counting: a loop of encodes, decodes and renders leaves neither Python objects nor library buffers
# behind. The decoded arrays hold the library's buffer (no copy), so a lost capsule would show as memory.
import gc
import sys
import tracemalloc
import weakref

import numpy as np

import pvtc
from conftest import animation


def rss_bytes():
    with open("/proc/self/statm") as f:
        return int(f.read().split()[1]) * 4096


def test_arguments_and_results_are_released(tmp_path):
    data = animation(steps=3, z=8, y=16, x=16)
    before = sys.getrefcount(data)
    c = pvtc.encode(data, tmp_path / "a.pvtc", format="epvtc", quality="fast")
    img = pvtc.render(c, 1, renderer="reference", size=(16, 16))
    assert sys.getrefcount(data) == before
    v = c.decode(1)
    dead = [weakref.ref(v), weakref.ref(img), weakref.ref(c)]
    del v, img, c
    gc.collect()
    assert all(r() is None for r in dead)


def test_a_loop_does_not_grow(tmp_path):
    data = animation(steps=3, z=16, y=64, x=64)
    path = tmp_path / "a.pvtc"

    def one_round():
        c = pvtc.encode(data, path, format="epvtc", quality="fast")
        for t in range(c.steps):
            c.decode(t)
        pvtc.render(c, 1, renderer="reference", size=(24, 24))
        c.info
        c.verify()
        c.close()

    for _ in range(4):  # allocator and library caches settle
        one_round()
    gc.collect()
    tracemalloc.start()
    rss0 = rss_bytes()
    py0, _ = tracemalloc.get_traced_memory()
    for _ in range(25):
        one_round()
    gc.collect()
    py1, _ = tracemalloc.get_traced_memory()
    tracemalloc.stop()
    growth = rss_bytes() - rss0
    # Each round decodes three 64 KB steps that must all come back: keeping them would be 25 x 196 KB = 4.9 MB
    # (measured growth without a leak: 4 KB of RSS, 9 KB of Python objects).
    assert py1 - py0 < 64 * 1024, f"Python objects grew by {py1 - py0} bytes"
    assert growth < 2 * 1024 * 1024, f"RSS grew by {growth} bytes over 25 rounds"


def test_decoded_buffers_are_freed(tmp_path):
    data = animation(steps=1, z=64, y=128, x=128)  # 1 MiB a step
    c = pvtc.encode(data, tmp_path / "a.pvtc", format="raw")
    for _ in range(5):
        c.decode(0)
    rss0 = rss_bytes()
    for _ in range(200):  # 200 MiB if the arrays kept their buffers
        v = c.decode(0)
        assert v[0, 0, 0] == data[0, 0, 0, 0]
    del v
    assert rss_bytes() - rss0 < 16 * 1024 * 1024
