# pvtc.encode, pvtc.open and the Container against the tool: the same input and options give the same file
# byte for byte, the same decoded voxels, the same info, verify and quality reports.
import json

import numpy as np
import pytest

import pvtc
from conftest import animation, cli_json, nrrd_voxels, run_cli, write_nrrd


@pytest.mark.parametrize("fmt, dtype", [("raw", np.uint8), ("pvtc", np.uint8), ("epvtc", np.uint8),
                                        ("epvtc", np.float32)])
def test_encode_writes_the_tools_bytes(tmp_path, fmt, dtype):
    data = animation(dtype=dtype)
    nrrd = tmp_path / "in.nrrd"
    write_nrrd(nrrd, data)
    run_cli("encode", nrrd, "-o", tmp_path / "cli.pvtc", "-f", fmt, "--lzo", "fast", "--quality", "fast")
    c = pvtc.encode(data, tmp_path / "py.pvtc", format=fmt, lzo="fast", quality="fast")
    assert (tmp_path / "py.pvtc").read_bytes() == (tmp_path / "cli.pvtc").read_bytes()
    assert c.steps == data.shape[0] and c.shape == data.shape and c.format == fmt
    # A file path as input goes through the same importer as the tool.
    pvtc.encode(str(nrrd), tmp_path / "from_file.pvtc", format=fmt, lzo="fast", quality="fast")
    assert (tmp_path / "from_file.pvtc").read_bytes() == (tmp_path / "cli.pvtc").read_bytes()


def test_encode_defaults_are_the_tools(tmp_path, anim):
    write_nrrd(tmp_path / "in.nrrd", anim)
    run_cli("encode", tmp_path / "in.nrrd", "-o", tmp_path / "cli.pvtc")
    pvtc.encode(anim, tmp_path / "py.pvtc")
    assert (tmp_path / "py.pvtc").read_bytes() == (tmp_path / "cli.pvtc").read_bytes()


def test_the_range_origin_is_the_tools(tmp_path, anim):
    # An array's range is its data's; a container encoded with --range passes "given" on, as pvtc encode does.
    assert pvtc.encode(anim, tmp_path / "a.pvtc").info["range"]["origin"] == "data"
    write_nrrd(tmp_path / "in.nrrd", anim.astype(np.float32))
    run_cli("encode", tmp_path / "in.nrrd", "--range", "0:300", "-o", tmp_path / "given.pvtc")
    run_cli("encode", tmp_path / "given.pvtc", "-f", "raw", "-o", tmp_path / "cli.pvtc")
    c = pvtc.encode(str(tmp_path / "given.pvtc"), tmp_path / "py.pvtc", format="raw")
    assert c.info["range"]["origin"] == "given"
    assert (tmp_path / "py.pvtc").read_bytes() == (tmp_path / "cli.pvtc").read_bytes()


def test_strided_and_byte_swapped_arrays_encode_as_their_contiguous_copy(tmp_path):
    big = animation(steps=3, z=8, y=12, x=26, dtype=np.float32)
    view = big[:, ::2, :, ::2]  # not contiguous
    assert not view.flags.c_contiguous
    pvtc.encode(view, tmp_path / "view.pvtc", format="epvtc", quality="fast")
    pvtc.encode(np.ascontiguousarray(view), tmp_path / "copy.pvtc", format="epvtc", quality="fast")
    pvtc.encode(view.astype(">f4"), tmp_path / "swapped.pvtc", format="epvtc", quality="fast")
    assert (tmp_path / "view.pvtc").read_bytes() == (tmp_path / "copy.pvtc").read_bytes()
    assert (tmp_path / "swapped.pvtc").read_bytes() == (tmp_path / "copy.pvtc").read_bytes()


def test_a_three_dimensional_array_is_one_step(tmp_path, anim):
    c = pvtc.encode(anim[1], tmp_path / "one.pvtc", format="raw")
    assert c.shape == (1,) + anim.shape[1:]
    assert np.array_equal(c.decode(0), anim[1])


@pytest.mark.parametrize("fmt", ["raw", "pvtc", "epvtc"])
def test_decode_gives_the_tools_voxels(tmp_path, anim, fmt):
    c = pvtc.encode(anim, tmp_path / "a.pvtc", format=fmt, quality="fast")
    for profile in ["auto"] if fmt == "raw" else ["auto", "nvidia"]:
        run_cli("decode", tmp_path / "a.pvtc", "-o", tmp_path / "cli.nrrd", "--profile", profile)
        expected = nrrd_voxels(tmp_path / "cli.nrrd", anim.shape)
        got = np.stack([c.decode(t, profile=profile) for t in range(c.steps)])
        assert got.dtype == np.uint8 and got.shape == anim.shape
        assert np.array_equal(got, expected)
    if fmt == "raw":
        assert np.array_equal(got, anim)
    if fmt == "epvtc":
        run_cli("decode", tmp_path / "a.pvtc", "-o", tmp_path / "plain.nrrd", "--no-ccc")
        plain = np.stack([c.decode(t, ccc=False) for t in range(c.steps)])
        assert np.array_equal(plain, nrrd_voxels(tmp_path / "plain.nrrd", anim.shape))
        assert not np.array_equal(plain, got)  # the correction changes something


def test_decoded_array_owns_the_decoders_buffer(tmp_path, anim):
    c = pvtc.encode(anim, tmp_path / "a.pvtc", format="raw")
    v = c.decode(2)
    assert v.flags.c_contiguous and v.flags.writeable
    assert v.base is not None and not isinstance(v.base, np.ndarray)  # a capsule: the library's vector itself


def test_info_verify_and_group_bytes_match_the_tool(tmp_path, anim):
    path = str(tmp_path / "a.pvtc")
    c = pvtc.encode(anim, path, format="epvtc", lzo="best", quality="fast")
    assert c.info == cli_json("info", path)
    assert c.verify() == cli_json("verify", path)
    assert c.verify()["result"] == "OK"
    groups = c.info["groups"]
    assert c.groups == len(groups) == 2
    for g in range(c.groups):
        payload = c.group_bytes(g)
        assert payload.dtype == np.uint8 and payload.size == groups[g]["decoded_bytes"]
    raw = pvtc.encode(anim, tmp_path / "raw.pvtc", format="raw")
    assert raw.group_bytes(3).tobytes() == anim[3].tobytes()


def test_verify_reports_a_damaged_file(tmp_path, anim):
    path = tmp_path / "a.pvtc"
    pvtc.encode(anim, path, format="pvtc", quality="fast")
    b = bytearray(path.read_bytes())
    b[-5] ^= 0xFF  # inside the last group's payload
    path.write_bytes(bytes(b))
    c = pvtc.open(path)
    report = c.verify()
    assert report["result"] == "DAMAGED" and report["groups_good"] == report["groups"] - 1
    assert report == json.loads(run_cli("verify", path, "--json", check=False).stdout)
    with pytest.raises(pvtc.FileError, match="checksum"):
        c.decode(c.steps - 1)


@pytest.mark.parametrize("fmt", ["pvtc", "epvtc"])
def test_quality_matches_the_tool(tmp_path, anim, fmt):
    write_nrrd(tmp_path / "orig.nrrd", anim)
    path = str(tmp_path / "a.pvtc")
    c = pvtc.encode(anim, path, format=fmt, quality="fast")
    expected = cli_json("quality", path, "--original", tmp_path / "orig.nrrd")
    got = pvtc.quality(c, anim)
    assert got["original"] == "<array>"
    got["original"] = expected["original"]
    assert got == expected
    assert pvtc.quality(path, str(tmp_path / "orig.nrrd")) == expected
    assert len(got["steps"]) == anim.shape[0] and got["overall"]["max_abs"] > 0


def test_float_arrays_are_normalised_over_the_whole_animation(tmp_path):
    data = animation(dtype=np.float64)
    c = pvtc.encode(data, tmp_path / "a.pvtc", format="raw")
    lo, hi = float(data.min()), float(data.max())
    info = c.info
    assert info["range"]["min"] == pytest.approx(lo, rel=1e-6) and info["range"]["max"] == pytest.approx(hi, rel=1e-6)
    assert info["range"]["source_type"] == "float64"
    expected = np.rint((data.astype(np.float32).astype(np.float64) - lo) / (hi - lo) * 255)
    got = np.stack([c.decode(t) for t in range(c.steps)]).astype(np.float64)
    assert np.max(np.abs(got - expected)) <= 1 and np.mean(got == expected) > 0.99  # ties of float32 inputs
