# The library's error kinds as Python exceptions: FileError an OSError, UsageError a ValueError,
# UnsupportedError a RuntimeError, each with the library's message (the one the tool prints).
import subprocess

import numpy as np
import pytest

import pvtc
from conftest import BUILD, animation, run_cli


def test_the_classes():
    assert issubclass(pvtc.FileError, OSError)
    assert issubclass(pvtc.UsageError, ValueError)
    assert issubclass(pvtc.UnsupportedError, RuntimeError)


def tool_message(*args):
    r = run_cli(*args, check=False)
    assert r.stderr.startswith("pvtc: error: ")
    return r.returncode, r.stderr[len("pvtc: error: "):].strip()


def test_a_missing_file_is_a_file_error_with_the_tools_message(tmp_path):
    missing = str(tmp_path / "missing.pvtc")
    status, message = tool_message("info", missing)
    assert status == 4
    with pytest.raises(pvtc.FileError) as e:
        pvtc.open(missing)
    assert str(e.value) == message
    with pytest.raises(OSError):
        pvtc.render(missing)


def test_a_file_that_is_not_a_container(tmp_path):
    junk = tmp_path / "junk.pvtc"
    junk.write_bytes(b"not a container at all" * 10)
    status, message = tool_message("info", junk)
    with pytest.raises(pvtc.FileError) as e:
        pvtc.open(str(junk))
    assert status == 4 and str(e.value) == message


def test_usage_errors(tmp_path):
    data = np.zeros((2, 4, 4, 4), np.uint8)
    with pytest.raises(pvtc.UsageError, match="format must be raw, pvtc, epvtc or astc, not 'dxt5'"):
        pvtc.encode(data, tmp_path / "a.pvtc", format="dxt5")
    with pytest.raises(ValueError, match="lzo must be none, fast or best"):
        pvtc.encode(data, tmp_path / "a.pvtc", lzo="max")
    with pytest.raises(pvtc.UsageError, match="uint8, int16, uint16, float32 or float64"):
        pvtc.encode(data.astype(np.int64), tmp_path / "a.pvtc")
    with pytest.raises(pvtc.UsageError, match="dimensions"):
        pvtc.encode(np.zeros((4, 4), np.uint8), tmp_path / "a.pvtc")
    with pytest.raises(pvtc.UsageError, match="NaN or infinite"):
        pvtc.encode(np.full((1, 4, 4, 4), np.nan, np.float32), tmp_path / "a.pvtc")
    assert not (tmp_path / "a.pvtc").exists()  # nothing was written
    c = pvtc.encode(data, tmp_path / "b.pvtc", format="raw")
    with pytest.raises(pvtc.UsageError, match="step 2: .* has 2 steps"):
        c.decode(2)
    # The library names the keyword, never the tool's flag (pvtc decode --profile).
    with pytest.raises(pvtc.UsageError, match="^profile must be auto, ideal"):
        c.decode(0, profile="s3tc")
    with pytest.raises(pvtc.UsageError, match="^renderer must be gl, reference or ideal, not 'vulkan'$"):
        pvtc.render(c, renderer="vulkan")
    with pytest.raises(pvtc.UsageError, match="needs original="):
        pvtc.render(c, renderer="ideal")
    with pytest.raises(pvtc.UsageError, match="unknown probe 'nope'"):
        pvtc.probe(["nope"])
    with pytest.raises(pvtc.UsageError, match="transfer function|preset"):
        pvtc.render(c, renderer="reference", tf="no-such-preset", size=(8, 8))
    with pytest.raises(TypeError):
        pvtc.open(42)
    c.close()
    with pytest.raises(pvtc.UsageError, match="closed"):
        c.decode(0)


def test_a_missing_feature_is_an_unsupported_error(tmp_path):
    c = pvtc.encode(np.zeros((1, 4, 4, 4), np.uint8), tmp_path / "a.pvtc", format="raw")
    with pytest.raises(pvtc.UnsupportedError, match="softpipe"):  # names what the machine offers
        pvtc.render(c, driver="nosuch")
    with pytest.raises(RuntimeError):
        pvtc.render(c, driver="nosuch")
    # softpipe's float framebuffer model is exact up to 320x640 only: larger reference frames are refused.
    with pytest.raises(pvtc.UnsupportedError, match="tile cache"):
        pvtc.render(c, renderer="reference", reference_model="softpipe", size=(512, 512))


def test_arguments_of_the_wrong_type(tmp_path):
    # numpy makes a 0-d array of anything: the shape is then what is wrong.
    with pytest.raises(pvtc.UsageError, match="0 dimensions"):
        pvtc.encode(object(), tmp_path / "a.pvtc")
    with pytest.raises(pvtc.UsageError, match="0 dimensions"):
        pvtc.compare(object(), np.zeros((2, 2), np.uint8))
    with pytest.raises(TypeError):
        pvtc.encode(np.zeros((1, 4, 4, 4), np.uint8), 42)


def test_a_file_on_which_a_format_library_aborts_is_a_file_error_not_a_dead_interpreter(tmp_path):
    # GDCM asserts inside its meta-header reader on a DICOM slice cut at 160 bytes; the parse runs in a child
    # process (io/isolated_read.h), so the interpreter gets the tool's error and goes on.
    samples = tmp_path / "samples"
    samples.mkdir()
    subprocess.run([str(BUILD / "io" / "pvtc_io_samples"), str(samples)], check=True, capture_output=True)
    slice0 = samples / "heart" / "im0.dcm"
    slice0.write_bytes(slice0.read_bytes()[:160])
    status, message = tool_message("encode", samples / "heart", "-o", tmp_path / "t.pvtc")
    assert status == 4 and "the DICOM library (GDCM) stopped on this file: SIGABRT" in message
    with pytest.raises(pvtc.FileError) as e:
        pvtc.encode(str(samples / "heart"), tmp_path / "p.pvtc")
    # The same message but for the program's name, which the library's assertion prints ("python3: ...").
    assert str(e.value).split("SIGABRT")[0] == message.split("SIGABRT")[0]
    assert "Assertion" in str(e.value)
    assert not (tmp_path / "p.pvtc").exists()
    # The interpreter is whole: the next call works.
    pvtc.encode(animation(), tmp_path / "ok.pvtc")
