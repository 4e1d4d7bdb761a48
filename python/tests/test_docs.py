"""The code blocks of docs/python.md run as written (from the repository root); those on the shared
data sets skip when ../shared (or $MOTID_SHARED) does not have them."""
import os
import re

import pytest

ROOT = os.environ.get("MOTID_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
SHARED = os.environ.get("MOTID_SHARED") or os.path.join(ROOT, "..", "shared")
with open(os.path.join(ROOT, "docs", "python.md")) as f:
    BLOCKS = re.findall(r"```python\n(.*?)```", f.read(), re.S)


def test_the_page_has_examples():
    assert len(BLOCKS) >= 2


def shared_data_of(block):
    """The ../shared files a block names, itself or through the example configs it reads."""
    texts = [block]
    for config in re.findall(r"data/examples/[\w.-]+\.yaml", block):
        with open(os.path.join(ROOT, config)) as f:
            texts.append(f.read())
    return {p for text in texts for p in re.findall(r"\.\./shared/([\w./-]+)", text)}


@pytest.mark.parametrize("index", range(len(BLOCKS)))
def test_example_runs(index, monkeypatch, capsys):
    monkeypatch.chdir(ROOT)
    for needed in sorted(shared_data_of(BLOCKS[index])):
        if not os.path.exists(os.path.join(SHARED, needed)):
            pytest.skip(f"shared data not found: {needed}")
    exec(compile(BLOCKS[index], f"docs/python.md block {index}", "exec"), {})
    assert capsys.readouterr().out.strip()
