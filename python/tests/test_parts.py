# Encoding in parts (docs/importers.md, "Encoding in parts"): pvtc.encode(..., part=(k, n)) and pvtc.merge
# give the container one encode gives, byte for byte, for an array and a file; merge refuses a missing or
# duplicate part; and examples/dask_encode.py does the same on a dask.distributed LocalCluster of two worker
# processes.
import importlib.util
import sys

import numpy as np
import pytest

import pvtc
from conftest import ROOT, animation, run_cli


def parts_of(data, folder, n, **opts):
    files = []
    for k in range(n, 0, -1):  # any order
        f = folder / f"p{k}.part"
        assert pvtc.encode(data, f, part=(k, n), **opts) is None
        files.append(f)
    return files


@pytest.mark.parametrize("n", [1, 2, 5])
def test_array_parts_merge_to_one_encode(tmp_path, n):
    data = animation(steps=11, dtype=np.float32)
    pvtc.encode(data, tmp_path / "one.pvtc", format="epvtc", lzo="fast")
    merged = pvtc.merge(parts_of(data, tmp_path, n, format="epvtc", lzo="fast"), tmp_path / "merged.pvtc")
    assert merged.steps == 11
    assert (tmp_path / "merged.pvtc").read_bytes() == (tmp_path / "one.pvtc").read_bytes()


def test_file_parts_equal_the_cli_encode(tmp_path):
    run_cli("generate", "jet", "--size", "24x20x16", "--steps", "7", "--float", "-o", tmp_path / "j.nrrd")
    run_cli("encode", tmp_path / "j.nrrd", "-f", "pvtc", "-o", tmp_path / "cli.pvtc")
    pvtc.merge(parts_of(tmp_path / "j.nrrd", tmp_path, 3, format="pvtc"), tmp_path / "merged.pvtc")
    assert (tmp_path / "merged.pvtc").read_bytes() == (tmp_path / "cli.pvtc").read_bytes()


def test_merge_refuses_missing_and_duplicate_parts(tmp_path):
    data = animation(steps=9)
    files = sorted(parts_of(data, tmp_path, 3))
    with pytest.raises(ValueError, match="part 2 of 3 is missing"):
        pvtc.merge([files[0], files[2]], tmp_path / "out.pvtc")
    with pytest.raises(ValueError, match="both part 1 of 3"):
        pvtc.merge([files[0], *files], tmp_path / "out.pvtc")
    with pytest.raises(ValueError, match="part must be"):
        pvtc.encode(data, tmp_path / "x.part", part=(4, 3))
    assert not (tmp_path / "out.pvtc").exists()


def test_dask_example_on_a_local_cluster_is_byte_identical(tmp_path):
    spec = importlib.util.spec_from_file_location("dask_encode", ROOT / "examples" / "dask_encode.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    from dask.distributed import Client, LocalCluster

    run_cli("generate", "vortex", "--size", "32x32x24", "--steps", "10", "-o", tmp_path / "v.nrrd")
    run_cli("encode", tmp_path / "v.nrrd", "-f", "epvtc", "--lzo", "fast", "-o", tmp_path / "one.pvtc")
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as client:
        example.encode_in_parts(client, str(tmp_path / "v.nrrd"), str(tmp_path / "dask.pvtc"), 3, "epvtc", "fast")
        workers = client.run(lambda: __import__("os").getpid())
    assert len(set(workers.values())) == 2
    assert (tmp_path / "dask.pvtc").read_bytes() == (tmp_path / "one.pvtc").read_bytes()
