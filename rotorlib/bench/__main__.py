"""``python -m rotorlib.bench``: the workbook's speed benchmark (:func:`rotorlib.bench.cli.main`).

Notebook: 07_gep_response.ipynb
"""
import sys

from .cli import main

if __name__ == "__main__":
    sys.exit(main())
