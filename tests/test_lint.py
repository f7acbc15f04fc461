"""Lint in CI: ``ruff check .`` (the rules of pyproject.toml, on .py files and notebooks) finds nothing.

Skipped with a reason when ruff is not installed (it is in environment.txt and the ``dev`` extra,
so CI has it). CONTRIBUTING.md, *Lint and pre-commit*.
"""
import pathlib
import shutil
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]


def _ruff():
    """The ruff command: the executable next to this Python, then the one on PATH (None if neither)."""
    here = pathlib.Path(sys.executable).with_name("ruff")
    if here.is_file():
        return [str(here)]
    found = shutil.which("ruff")
    return [found] if found else None


def test_ruff_check_is_clean():
    cmd = _ruff()
    if cmd is None:
        pytest.skip("ruff is not installed (pip install ruff, or the dev extra: pip install -e .[dev])")
    res = subprocess.run(cmd + ["check", ".", "--output-format", "concise", "--no-cache"], cwd=ROOT,
                         capture_output=True, text=True, timeout=300)
    assert res.returncode == 0, f"ruff check . found:\n{res.stdout}{res.stderr}"


def test_temporary_ignores_still_needed():
    """Each TEMPORARY per-file ignore of pyproject.toml still silences something: a line whose file
    is clean without it is stale and must go (CONTRIBUTING.md, *Lint and pre-commit*)."""
    cmd = _ruff()
    if cmd is None:
        pytest.skip("ruff is not installed")
    import tomllib
    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text())
    ignores = cfg["tool"]["ruff"]["lint"]["per-file-ignores"]
    text = (ROOT / "pyproject.toml").read_text()
    temporary = text[text.index("# TEMPORARY"):] if "# TEMPORARY" in text else ""
    stale = []
    for path, codes in ignores.items():
        if "*" in path or f'"{path}"' not in temporary:
            continue
        res = subprocess.run(cmd + ["check", path, "--select", ",".join(codes), "--no-cache", "--isolated",
                                    "--line-length", "130", "--extension", "ipynb:ipynb", "--quiet"],
                             cwd=ROOT, capture_output=True, text=True, timeout=120)
        if res.returncode == 0:
            stale.append(path)
    assert not stale, f"TEMPORARY per-file ignores no longer needed (delete them): {stale}"
