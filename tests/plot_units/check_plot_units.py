#!/usr/bin/env python3
"""Every plot axis names its quantity and unit: checks each `x_label = ...` / `y_label = ...` of
a plot in the C++ sources of apps/ and libs/*/src.

Usage: check_plot_units.py ROOT

An assignment passes when its value is a string literal "quantity [unit]", or is built by
AxisLabel() or JointQuantityLabel() (motid/viz/plot.h, motid/viz/axis_labels.h). A value passed
through from elsewhere (a parameter) needs a `// units: ...` comment on the line or the line
before saying where the unit comes from. Exit 1 with the file and line of each offender.
"""

import glob
import os
import re
import sys

ASSIGN = re.compile(r"\b([xy]_label)\s*=\s*([^;]+);")
LITERAL = re.compile(r'^"[^"]*\S \[[^"\]]+\]"$')


def ok(value):
    value = value.strip()
    if "AxisLabel(" in value or "JointQuantityLabel(" in value:
        return True
    return bool(LITERAL.match(value))


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else "."
    files = sorted(glob.glob(os.path.join(root, "apps", "**", "*.cc"), recursive=True) +
                   glob.glob(os.path.join(root, "libs", "*", "src", "*.cc")))
    bad, checked = [], 0
    for path in files:
        with open(path, encoding="utf-8") as f:
            text = f.read()
        lines = text.split("\n")
        for m in ASSIGN.finditer(text):  # a statement may span lines
            checked += 1
            value = " ".join(m.group(2).split())
            if ok(value):
                continue
            first = text.count("\n", 0, m.start())
            last = text.count("\n", 0, m.end())
            if any("// units:" in lines[k] for k in range(max(0, first - 1), last + 1)):
                continue
            bad.append("%s:%d: %s = %s (no 'quantity [unit]')" %
                       (os.path.relpath(path, root), first + 1, m.group(1), value))
    for b in bad:
        print(b)
    print("%d axis labels checked, %d without a unit" % (checked, len(bad)))
    if checked < 5:
        print("too few axis labels found: the scan is broken")
        return 1
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
