#!/usr/bin/env python3
"""Report (and with ``--fix`` remove) trailing whitespace in text files.

Usage: ``python scripts/check_whitespace.py [--fix] FILE ...``; exits 1 when a file has a line ending
in spaces or tabs. The pre-commit hook (.pre-commit-config.yaml) passes the staged text files;
standard library only, so it runs offline.
"""
import sys
from pathlib import Path


def offending_lines(text):
    """1-based numbers of the lines of ``text`` that end in a space or a tab."""
    return [i for i, line in enumerate(text.splitlines(), 1) if line != line.rstrip(" \t")]


def main(argv=None):
    args = sys.argv[1:] if argv is None else list(argv)
    fix = "--fix" in args
    bad = 0
    for name in (a for a in args if a != "--fix"):
        path = Path(name)
        try:
            text = path.read_text(encoding="utf-8")
        except (OSError, UnicodeDecodeError):
            continue                       # binary or unreadable: not a text file to check
        lines = offending_lines(text)
        if not lines:
            continue
        bad += 1
        print(f"{path}: trailing whitespace on line(s) {', '.join(map(str, lines[:10]))}"
              f"{' ...' if len(lines) > 10 else ''}")
        if fix:
            ends = text.endswith("\n")
            path.write_text("\n".join(line.rstrip(" \t") for line in text.splitlines()) + ("\n" if ends else ""),
                            encoding="utf-8")
    return 1 if bad and not fix else 0


if __name__ == "__main__":
    sys.exit(main())
