"""Type hints in CI: ``mypy`` (the ``[tool.mypy]`` section of pyproject.toml: the package, three tiers of
strictness) reports no error, and the package ships its hints (``rotorlib/py.typed``, PEP 561).

Skipped with a reason when mypy is not installed (it is in environment.txt and the ``dev`` extra, so CI
has it). CONTRIBUTING.md, *Type hints*.
"""
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]


def test_mypy_is_clean():
    pytest.importorskip("mypy", reason="mypy is not installed (pip install mypy, or the dev extra: pip install -e .[dev])")
    res = subprocess.run([sys.executable, "-m", "mypy", "--no-error-summary", "--hide-error-context"], cwd=ROOT,
                         capture_output=True, text=True, timeout=600)
    assert res.returncode == 0, f"mypy found:\n{res.stdout}{res.stderr}"


def test_the_typed_api_is_checked_and_shipped():
    """py.typed ships in the wheel (package-data); the fully typed tier names modules that exist and
    annotates every def there (so the strict setting is not vacuous)."""
    import ast
    import tomllib
    assert (ROOT / "rotorlib" / "py.typed").is_file()
    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text())
    assert "py.typed" in cfg["tool"]["setuptools"]["package-data"]["rotorlib"]
    strict = [o for o in cfg["tool"]["mypy"]["overrides"] if o.get("disallow_untyped_defs")]
    assert strict, "no fully typed tier in [tool.mypy]"
    for module in strict[0]["module"]:
        base = ROOT / pathlib.Path(*module.removesuffix(".*").split("."))
        files = sorted(base.glob("*.py")) if module.endswith(".*") else \
            [base / "__init__.py"] if base.is_dir() else [base.with_suffix(".py")]
        assert files and all(f.is_file() for f in files), module
        for f in files:
            for node in ast.walk(ast.parse(f.read_text())):
                if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
                    assert node.returns is not None, f"{f.name}: {node.name} has no return annotation"
