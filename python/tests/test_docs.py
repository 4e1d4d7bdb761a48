"""The code blocks of docs/python.md run as written (from the repository root)."""
import os
import re

import pytest

ROOT = os.environ.get("MOTID_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
with open(os.path.join(ROOT, "docs", "python.md")) as f:
    BLOCKS = re.findall(r"```python\n(.*?)```", f.read(), re.S)


def test_the_page_has_examples():
    assert len(BLOCKS) >= 2


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_example_runs(index, monkeypatch, capsys):
    monkeypatch.chdir(ROOT)
    exec(compile(BLOCKS[index], f"docs/python.md block {index}", "exec"), {})
    assert capsys.readouterr().out.strip()
