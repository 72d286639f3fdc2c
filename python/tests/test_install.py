# cmake --install puts the module where the prefix's Python finds it (PREFIX/lib/pythonX.Y/site-packages).
import os
import subprocess
import sys

from conftest import BUILD


def test_installed_module_imports(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", str(BUILD), "--prefix", str(prefix), "--component", "python"],
                   check=True, capture_output=True)
    site = prefix / "lib" / f"python{sys.version_info.major}.{sys.version_info.minor}" / "site-packages"
    assert len(list(site.glob("pvtc.*.so"))) == 1
    env = dict(os.environ, PYTHONPATH=str(site))
    # From an empty directory: the current one (build/python under CTest) comes first on sys.path.
    out = subprocess.run([sys.executable, "-c", "import pvtc; print(pvtc.__file__); print(pvtc.__version__)"],
                         env=env, cwd=tmp_path, check=True, capture_output=True, text=True).stdout.split()
    assert out[0].startswith(str(site)) and out[1].count(".") == 2
