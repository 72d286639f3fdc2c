# pvtc.probe and pvtc.conform against `pvtc probe --json` and `pvtc conform --json` (a few cases: each runs
# on llvmpipe).
import numpy as np

import pvtc
from conftest import cli_json


def without_timings(x):
    if isinstance(x, dict):
        return {k: without_timings(v) for k, v in x.items() if k != "seconds"}
    if isinstance(x, list):
        return [without_timings(v) for v in x]
    return x


def test_probe_matches_the_tool():
    expected = cli_json("probe", "--probe", "blend", "--probe", "layer", "--samples", 512, "--seed", 3)
    got = pvtc.probe(["blend", "layer"], samples=512, seed=3)
    assert got == expected
    assert [p["name"] for p in got["probes"]] == ["blend", "layer"] and got["passed"] is True


def test_conform_matches_the_tool(tmp_path):
    pattern = "frame-pvtc-padded"
    expected = cli_json("conform", "--filter", pattern)
    got = pvtc.conform("default", filter=pattern, report=str(tmp_path / "report"))
    assert without_timings(got) == without_timings(expected)
    assert [c["name"] for c in got["cases"]] == [pattern]
    assert (tmp_path / "report" / "report.html").is_file()
