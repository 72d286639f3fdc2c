# pvtc.compare against `pvtc compare --json` on the same images (arrays here, PNG files there).
import numpy as np
import pytest
from PIL import Image

import pvtc
from conftest import run_cli
import json


def images():
    rng = np.random.default_rng(3)
    a = rng.integers(0, 256, (23, 31, 4), dtype=np.uint8)
    b = a.copy()
    b[5, 7, 1] = np.uint8(a[5, 7, 1] ^ 0x10)  # one sample far off
    b[10:14, 3:9, 0] = np.clip(a[10:14, 3:9, 0].astype(int) + 2, 0, 255).astype(np.uint8)  # a patch a little off
    return a, b


def tool_report(tmp_path, a, b, *options):
    Image.fromarray(a).save(tmp_path / "a.png")
    Image.fromarray(b).save(tmp_path / "b.png")
    r = run_cli("compare", tmp_path / "a.png", tmp_path / "b.png", "--json", *options, check=False)
    return r.returncode, json.loads(r.stdout)


def without_paths(report):
    report["a"].pop("path"), report["b"].pop("path")
    return report


@pytest.mark.parametrize("thresholds", [{}, {"fail": 3, "failpercent": 1, "warn": 1},
                                        {"fail": 20, "hardfail": 40, "warn": 1, "warnpercent": 50}])
def test_compare_matches_the_tool(tmp_path, thresholds):
    a, b = images()
    options = [x for k, v in thresholds.items() for x in (f"--{k}", v)]
    status, expected = tool_report(tmp_path, a, b, *options)
    got = pvtc.compare(a, b, **thresholds)
    assert got["a"]["path"] == "<array>"
    assert without_paths(got) == without_paths(expected)
    assert {0: "PASS", 1: "WARNING", 2: "FAILURE"}[status] == got["verdict"]
    # Paths are read as the tool reads them.
    assert without_paths(pvtc.compare(tmp_path / "a.png", str(tmp_path / "b.png"), **thresholds)) == got


def test_identical_images_pass(tmp_path):
    a, _ = images()
    r = pvtc.compare(a, a.copy())
    assert r["verdict"] == "PASS" and r["max_error"]["value"] == 0 and r["psnr"] is None  # inf as null


def test_a_size_mismatch(tmp_path):
    a, b = images()
    status, expected = tool_report(tmp_path, a, b[:, :-1])
    got = pvtc.compare(a, b[:, :-1])  # a strided view, read in place
    assert status == 3 and got["size_mismatch"] is True
    assert without_paths(got) == without_paths(expected)


def test_bad_thresholds_are_usage_errors():
    a, b = images()
    with pytest.raises(pvtc.UsageError, match="fail must be a number >= 0"):
        pvtc.compare(a, b, fail=-1)
    with pytest.raises(pvtc.UsageError, match="uint8, uint16, float16, float32 or float64"):
        pvtc.compare(a.astype(np.int32), b)
