# pre-commit hooks (CONTRIBUTING.md, *Lint and pre-commit*). Every hook is `repo: local`: it runs the
# tools already in the project's environment (environment.txt), so `pre-commit run --all-files` works
# offline -- nothing is cloned or downloaded. Install once: `pre-commit install`.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff (lint, rules in pyproject.toml)
        entry: ruff check --force-exclude
        language: system
        types_or: [python, jupyter]
        require_serial: true
      - id: notebooks-clean
        name: notebooks carry no outputs, execution counts or widget state
        entry: python scripts/check_notebooks.py
        language: system
        files: \.ipynb$
      - id: trailing-whitespace
        name: no trailing whitespace
        entry: python scripts/check_whitespace.py
        language: system
        types: [text]
        exclude: \.(ipynb|csv)$
