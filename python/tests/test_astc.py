# pvtc.encode(format="astc", footprint=..., group_steps=...) against the tool (issue 26): the same file byte for
# byte, the footprint and steps recorded, decode and quality as `pvtc decode` and `pvtc quality`, and the
# tool's messages for a bad footprint or step count.
import numpy as np
import pytest

import pvtc
from conftest import animation, cli_json, nrrd_voxels, run_cli, write_nrrd


@pytest.mark.parametrize("footprint, steps, name", [("5x5", 4, "astc-5x5-rgba"), ("4x4", 3, "astc-4x4-rgb"),
                                                    ("3x3x3", 4, "astc-3x3x3-rgba")])
def test_astc_encode_writes_the_tools_bytes(tmp_path, footprint, steps, name):
    data = animation(steps=6)
    write_nrrd(tmp_path / "in.nrrd", data)
    run_cli("encode", tmp_path / "in.nrrd", "-o", tmp_path / "cli.pvtc", "-f", "astc", "--footprint", footprint,
            "--group-steps", steps, "--quality", "fast")
    c = pvtc.encode(data, tmp_path / "py.pvtc", format="astc", footprint=footprint, group_steps=steps,
                    quality="fast")
    assert (tmp_path / "py.pvtc").read_bytes() == (tmp_path / "cli.pvtc").read_bytes()
    assert c.format == name and c.steps == 6 and c.groups == -(-6 // steps)
    assert c.info["astc"] == {"footprint": footprint, "steps_per_group": steps}
    run_cli("decode", tmp_path / "py.pvtc", "-o", tmp_path / "cli.nrrd")
    expected = nrrd_voxels(tmp_path / "cli.nrrd", data.shape)
    got = np.stack([c.decode(t) for t in range(c.steps)])
    assert np.array_equal(got, expected)
    q = pvtc.quality(str(tmp_path / "py.pvtc"), str(tmp_path / "in.nrrd"))
    assert q == cli_json("quality", tmp_path / "py.pvtc", "--original", tmp_path / "in.nrrd")
    assert sorted(q["channels"]) == sorted("RGBA"[:steps])
    assert q["overall"]["psnr"] > 30 and len(q["steps"]) == 6


def test_astc_defaults_are_the_tools(tmp_path, anim):
    write_nrrd(tmp_path / "in.nrrd", anim)
    run_cli("encode", tmp_path / "in.nrrd", "-o", tmp_path / "cli.pvtc", "-f", "astc")
    c = pvtc.encode(anim, tmp_path / "py.pvtc", format="astc")
    assert (tmp_path / "py.pvtc").read_bytes() == (tmp_path / "cli.pvtc").read_bytes()
    assert c.format == "astc-5x5-rgba"


def test_astc_bad_footprint_and_steps(tmp_path, anim):
    with pytest.raises(pvtc.UsageError, match=r"footprint must be an ASTC footprint, 4x4, 5x4, .* or 6x6x6, not '7x7'"):
        pvtc.encode(anim, tmp_path / "a.pvtc", format="astc", footprint="7x7")
    with pytest.raises(ValueError, match=r"group_steps must be 3 \(steps in R, G, B\) or 4 \(R, G, B, A\)"):
        pvtc.encode(anim, tmp_path / "a.pvtc", format="astc", group_steps=2)
    assert not (tmp_path / "a.pvtc").exists()
