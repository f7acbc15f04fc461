"""Packaging: the wheel, installed non-editable, runs the main job from any directory and finds the data.

A wheel of a clean copy of the repository (``pip wheel --no-deps``) is installed into a fresh venv
(``--system-site-packages``, plus a path to this environment's packages so numpy & co. need no download;
the editable install of this checkout is not seen: a ``.pth`` path entry does not run the checkout's import
hooks); then, from an unrelated directory, ``rotorlib`` must be imported from the venv,
``rotorlib.viscoelastic.DATA_DIR`` must be inside it, and ``python -m rotorlib.paper --no-figures --no-timings
--out X`` must run. The wheel, the venv and that run are session fixtures of tests/conftest.py (``wheel``,
``installed_wheel``, ``wheel_main_job``): tests/test_reproducibility.py compares the run's summary.json byte for
byte with the one this process computes.
"""
import json
import zipfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def test_wheel_ships_the_data_and_every_package(wheel):
    names = set(zipfile.ZipFile(wheel).namelist())
    for csv in sorted((ROOT / "data").glob("*.csv")):
        assert f"rotorlib/data/{csv.name}" in names, csv.name
    tracked = [p.relative_to(ROOT).as_posix() for p in (ROOT / "rotorlib").rglob("*.py") if "__pycache__" not in p.parts]
    missing = [p for p in tracked if p not in names]
    assert not missing, f"modules missing from the wheel: {missing}"
    assert "rotorlib/py.typed" in names          # PEP 561: a user's mypy reads the package's hints


def test_installed_wheel_runs_the_main_job_from_elsewhere(installed_wheel, wheel_main_job):
    w = installed_wheel
    where = w.run("-c", "import rotorlib, rotorlib.viscoelastic as m; print(rotorlib.__file__); "
                        "print(m.DATA_DIR); print(sorted(m.load_table4()))")
    lib_file, data_dir, materials = where.stdout.strip().splitlines()
    assert Path(lib_file).resolve().is_relative_to(w.site.resolve()), f"imported {lib_file}, not the wheel in {w.site}"
    assert Path(data_dir).resolve().is_relative_to(w.site.resolve()), f"data from {data_dir}, not the wheel"
    assert materials == "['Butylic', 'Neoprene']"
    summary = json.loads((wheel_main_job / "summary.json").read_text())
    # the README's first results row (tests/test_readme.py pins the whole table against the model)
    assert summary["didactic"]["natural_frequencies_hz"][0] == pytest.approx(67.22, abs=0.01)
    assert (wheel_main_job / "claims.md").is_file()
