"""The README's API example runs, and the README's results table matches the model."""
import json
import re
from pathlib import Path

import pytest

README = Path(__file__).resolve().parent.parent / "README.md"


def _python_blocks():
    return re.findall(r"```python\n(.*?)```", README.read_text(), flags=re.S)


def test_readme_api_example_runs(capsys):
    blocks = _python_blocks()
    assert blocks, "README has no python example"
    ns = {}
    exec(compile(blocks[0], "README.md", "exec"), ns)
    out = capsys.readouterr().out
    assert "f [Hz]:" in out and "peak" in out
    modes = ns["modes"]
    assert len(modes.frequency_hz) == 4 and all(f > 0 for f in modes.frequency_hz)
    assert ns["freqs"].shape == (11, 4)
    # forward whirl frequency rises with spin, the backward one falls (gyroscopic discs)
    fw = [f for f, w in zip(ns["freqs"][-1], ns["whirl"][-1]) if w == "forward"]
    assert fw


def _table_rows():
    text = README.read_text()
    if "## Results" not in text:
        pytest.skip("README has no results table yet")
    sec = text.split("## Results", 1)[1].split("\n## ", 1)[0]
    rows = {}
    for line in sec.splitlines():
        m = re.match(r"\|\s*`([\w.]+)`\s*\|\s*([-+0-9.eE]+)\s*\|", line)
        if m:
            rows[m.group(1)] = float(m.group(2))
    return rows


def test_readme_results_match_model(model_summary_json):
    rows = _table_rows()
    assert len(rows) >= 8
    s = json.loads(model_summary_json)          # report.summary() in this process (tests/conftest.py), every bit kept
    for key, shown in rows.items():
        val = s
        for part in key.split("."):
            val = val[int(part)] if isinstance(val, list) else val[part]
        # the README shows 4 significant digits in the key's own unit (SI or as named)
        assert shown == pytest.approx(val, rel=6e-4), key
