#!/usr/bin/env python3
"""Check that notebooks are committed clean: no outputs, no execution counts, no widget state,
and a cell id on every cell.

Usage: ``python scripts/check_notebooks.py [NOTEBOOK ...]`` (default: every ``notebooks/*.ipynb``).
Exits 1 and names each offending notebook and cell; the fix is
``jupyter nbconvert --clear-output --inplace NOTEBOOK`` (and removing ``metadata.widgets``).
Used by the pre-commit hook (.pre-commit-config.yaml) and by tests/test_notebooks_clean.py, so CI
enforces it. Standard library only: it reads the JSON, it does not import rotorlib or nbformat.
"""
import json
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent


def problems(path):
    """The list of reasons ``path`` (an .ipynb file) is not clean; empty when it is."""
    try:
        nb = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        return [f"cannot be read as JSON ({exc})"]
    found = []
    if "widgets" in nb.get("metadata", {}):
        found.append("metadata.widgets (widget state) is present")
    for i, cell in enumerate(nb.get("cells", [])):
        where = f"cell {i}"
        if "id" not in cell:
            found.append(f"{where} has no cell id")
        if cell.get("cell_type") == "code":
            if cell.get("outputs"):
                found.append(f"{where} has outputs")
            if cell.get("execution_count") is not None:
                found.append(f"{where} has an execution count")
        if "widgets" in cell.get("metadata", {}):
            found.append(f"{where} carries widget state in its metadata")
    return found


def main(argv=None):
    paths = [Path(p) for p in (sys.argv[1:] if argv is None else argv)]
    paths = [p for p in paths if p.suffix == ".ipynb"] if paths else sorted((ROOT / "notebooks").glob("*.ipynb"))
    bad = 0
    for path in paths:
        for reason in problems(path):
            print(f"{path}: {reason}")
            bad += 1
    if bad:
        print("clear with: jupyter nbconvert --clear-output --inplace NOTEBOOK "
              "(and drop metadata.widgets)", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
