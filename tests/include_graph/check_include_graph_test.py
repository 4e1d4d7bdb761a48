#!/usr/bin/env python3
"""Tests of tools/check_include_graph on small made-up trees: it passes a tree that follows its
graph and fails, naming the file and line, on a forbidden include, an unknown library, a cycle and
a malformed graph.

    check_include_graph_test.py CHECKER
"""
import pathlib
import subprocess
import sys
import tempfile

GRAPH = """# Libraries
```include-graph
core:
model: core
io: core
calib: model io
```
"""


def make_tree(root, files, graph=GRAPH):
    (root / "docs" / "design").mkdir(parents=True)
    (root / "docs" / "design" / "architecture.md").write_text(graph)
    for path, text in files.items():
        p = root / path
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(text)


def run(checker, root):
    r = subprocess.run([sys.executable, checker, "--root", str(root)], capture_output=True,
                       text=True)
    return r.returncode, r.stdout + r.stderr


GOOD = {
    "libs/core/include/motid/core/error.h": "#pragma once\n",
    "libs/model/src/model.cc": '#include "motid/core/error.h"\n#include "motid/model/model.h"\n',
    "libs/io/include/motid/io/trc.h": '#include "motid/core/error.h"\n',
    # calib reaches core through model and io
    "libs/calib/src/fit.cc": '#include "motid/model/model.h"\n#include "motid/io/trc.h"\n'
                             '#include <motid/core/error.h>\n',
    # tests may include more than their library
    "libs/io/tests/trc_test.cc": '#include "motid/calib/fit.h"\n',
}


def main():
    checker = sys.argv[1]
    failures = []

    def expect(name, files, code, words, graph=GRAPH):
        with tempfile.TemporaryDirectory() as d:
            root = pathlib.Path(d)
            make_tree(root, files, graph)
            got, text = run(checker, root)
        if got != code or any(w not in text for w in words):
            failures.append(f"{name}: exit {got} (expected {code}), output:\n{text}")

    expect("a tree that follows the graph passes", GOOD, 0, ["4 libraries"])
    bad = dict(GOOD)
    bad["libs/io/src/trc.cc"] = '#include <vector>\n\n#include "motid/model/model.h"\n'
    expect("io including model is forbidden", bad, 1,
           ["libs/io/src/trc.cc:3:", "io may not include motid/model/", "it may use: core"])
    upward = dict(GOOD)
    upward["libs/core/include/motid/core/x.h"] = '  #  include "motid/calib/fit.h"\n'
    expect("an upward include in a public header is forbidden", upward, 1,
           ["libs/core/include/motid/core/x.h:1:", "core may not include motid/calib/"])
    unknown = dict(GOOD)
    unknown["libs/extra/src/a.cc"] = "\n"
    expect("a library missing from the graph fails", unknown, 1, ["'extra' is not in the"])
    expect("a cycle is a malformed graph", GOOD, 2, ["cycle"],
           graph="```include-graph\ncore: io\nmodel: core\nio: core\ncalib: model\n```\n")
    expect("an unknown dependency is a malformed graph", GOOD, 2, ["'viz'"],
           graph="```include-graph\ncore:\nmodel: viz\nio: core\ncalib: model io\n```\n")
    expect("no graph block is a malformed graph", GOOD, 2, ["no ```include-graph"],
           graph="# nothing here\n")

    for f in failures:
        print("FAILED: " + f, file=sys.stderr)
    print(f"{7 - len(failures)} of 7 checks passed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
