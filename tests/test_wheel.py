"""Packaging: the wheel, installed non-editable, runs the main job from any directory and finds the data.

Builds a wheel of a clean copy of the repository (``pip wheel --no-deps``), installs it into a
fresh venv (``--system-site-packages``, plus a path to this environment's packages so numpy & co.
need no download; the editable install of this checkout is not seen: a ``.pth`` path entry does
not run the checkout's import hooks), then from an unrelated directory checks that ``rotorlib``
is imported from the venv, that ``rotorlib.viscoelastic.DATA_DIR`` is inside it, and runs
``python -m rotorlib.paper --no-figures --no-timings --out X``.
"""
import importlib.util
import json
import os
import shutil
import subprocess
import sys
import sysconfig
import venv
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SKIP_TOP = {".git", ".venv", "venv", "build", "dist", "figures", "notebooks", ".hypothesis", ".pytest_cache"}
SKIP_ANY = {"__pycache__", ".ipynb_checkpoints"}


def _ignore(directory, names):
    top = Path(directory).resolve() == ROOT
    return [n for n in names if n in SKIP_ANY or n.endswith(".egg-info") or (top and n in SKIP_TOP)]


def _run(cmd, cwd, env=None, timeout=900):
    res = subprocess.run(cmd, cwd=cwd, env=env, capture_output=True, text=True, timeout=timeout)
    assert res.returncode == 0, f"{' '.join(map(str, cmd))} failed ({res.returncode}):\n{res.stdout}\n{res.stderr}"
    return res


@pytest.fixture(scope="module")
def wheel(tmp_path_factory):
    """A wheel built from a clean copy of the sources (no stale build/ or egg-info)."""
    tmp = tmp_path_factory.mktemp("wheel")
    src = tmp / "src"
    shutil.copytree(ROOT, src, ignore=_ignore)
    cmd = [sys.executable, "-m", "pip", "wheel", "--no-deps", ".", "-w", str(tmp / "dist"), "-q"]
    if all(importlib.util.find_spec(m) is not None for m in ("setuptools", "wheel")):
        cmd[4:4] = ["--no-build-isolation", "--no-index"]    # offline: this environment's setuptools and wheel
    _run(cmd, cwd=src)
    wheels = sorted((tmp / "dist").glob("rotorlib-*.whl"))
    assert len(wheels) == 1, wheels
    return wheels[0]


def test_wheel_ships_the_data_and_every_package(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for csv in sorted((ROOT / "data").glob("*.csv")):
        assert f"rotorlib/data/{csv.name}" in names, csv.name
    tracked = [p.relative_to(ROOT).as_posix() for p in (ROOT / "rotorlib").rglob("*.py") if "__pycache__" not in p.parts]
    missing = [p for p in tracked if p not in names]
    assert not missing, f"modules missing from the wheel: {missing}"
    assert "rotorlib/py.typed" in names          # PEP 561: a user's mypy reads the package's hints


def test_installed_wheel_runs_the_main_job_from_elsewhere(wheel, tmp_path):
    env_dir = tmp_path / "venv"
    venv.EnvBuilder(system_site_packages=True, with_pip=False).create(env_dir)
    py = env_dir / ("Scripts/python.exe" if os.name == "nt" else "bin/python")
    site = Path(_run([str(py), "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"],
                     cwd=tmp_path).stdout.strip())
    # this environment's packages (numpy, scipy, pandas, matplotlib) as a plain path entry: its
    # .pth files -- among them the editable install of this checkout -- are not executed
    (site / "zz_parent_env.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    _run([sys.executable, "-m", "pip", "install", "--no-deps", "--no-index", "--target", str(site), str(wheel), "-q"],
         cwd=tmp_path)
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME", "VIRTUAL_ENV")}
    env.update(MPLBACKEND="Agg", OPENBLAS_NUM_THREADS="1", PYTHONNOUSERSITE="1")
    where = _run([str(py), "-c", "import rotorlib, rotorlib.viscoelastic as m; print(rotorlib.__file__); "
                                 "print(m.DATA_DIR); print(sorted(m.load_table4()))"], cwd=work, env=env)
    lib_file, data_dir, materials = where.stdout.strip().splitlines()
    assert Path(lib_file).resolve().is_relative_to(site.resolve()), f"imported {lib_file}, not the wheel in {site}"
    assert Path(data_dir).resolve().is_relative_to(site.resolve()), f"data from {data_dir}, not the wheel"
    assert materials == "['Butylic', 'Neoprene']"
    out = work / "X"
    _run([str(py), "-m", "rotorlib.paper", "--no-figures", "--no-timings", "--out", str(out)], cwd=work, env=env)
    summary = json.loads((out / "summary.json").read_text())
    # the README's first results row (tests/test_readme.py pins the whole table against the model)
    assert summary["didactic"]["natural_frequencies_hz"][0] == pytest.approx(67.22, abs=0.01)
    assert (out / "claims.md").is_file()
