# The GIL is released while encoding, decoding and rendering: another Python thread runs meanwhile.
#
# How it is shown without timing: with a switch interval of 1000 s a thread that holds the GIL never hands it
# over while it runs bytecode, so the only way the main thread gets to run while the worker is between
# `busy = True` and `busy = False` is the worker's call letting the GIL go. The main thread sleeps 1 ms at a
# time (releasing the GIL) and counts how often it finds the worker busy: 0 if the call kept the GIL.
import sys
import threading
import time

import numpy as np
import pytest

import pvtc
from conftest import animation


def main_thread_runs_during(call, repeat):
    state = {"busy": False, "done": False, "seen": 0, "error": None}

    def worker():
        try:
            for _ in range(repeat):
                state["busy"] = True
                call()
                state["busy"] = False
        except Exception as e:  # reported in the test's thread
            state["error"] = e
        state["busy"] = False
        state["done"] = True

    old = sys.getswitchinterval()
    sys.setswitchinterval(1000)
    try:
        t = threading.Thread(target=worker)
        t.start()
        while not state["done"]:
            if state["busy"]:
                state["seen"] += 1
            time.sleep(0.001)
        t.join()
    finally:
        sys.setswitchinterval(old)
    if state["error"]:
        raise state["error"]
    return state["seen"]


@pytest.fixture(scope="module")
def container(tmp_path_factory):
    d = tmp_path_factory.mktemp("gil")
    return pvtc.encode(animation(steps=3, z=32, y=128, x=128), d / "a.pvtc", format="epvtc", quality="fast")


def test_encode_releases_the_gil(tmp_path):
    data = animation(steps=3, z=24, y=48, x=48)
    assert main_thread_runs_during(lambda: pvtc.encode(data, tmp_path / "b.pvtc", format="epvtc"), 3) > 0


def test_decode_releases_the_gil(container):
    assert main_thread_runs_during(lambda: container.decode(2), 40) > 0


@pytest.mark.parametrize("renderer", ["gl", "reference"])
def test_render_releases_the_gil(container, renderer):
    assert main_thread_runs_during(lambda: pvtc.render(container, 1, renderer=renderer, size=(48, 48)), 4) > 0


def test_a_call_that_keeps_the_gil_is_caught():
    # The method itself: a pure-Python busy loop holds the GIL, so the main thread never sees it busy.
    def spin():
        end = time.perf_counter() + 0.05
        while time.perf_counter() < end:
            pass

    assert main_thread_runs_during(spin, 3) == 0
