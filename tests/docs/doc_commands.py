#!/usr/bin/env python3
"""Runs every `motid ...` command shown in the code blocks of README.md and docs/*.md (not in
```text blocks, which show what a command prints).

Usage: doc_commands.py --motid PATH --root SOURCE_DIR [--full] [--list]

A synopsis line (with [optional] parts, a|b choices, ... or placeholders in capitals such as
CONFIG.yaml) is checked against `motid SUB --help`: the subcommand exists and every --option it
shows is one the subcommand takes. Every other line is run from the repository root, as the docs
show it, with its --out/--output folders moved into a temporary folder; it must exit 0, and a JSON
report on stdout must parse and end with a newline. Without --full, the long runs (optimize,
excite, calibrate, identify, dynamics) are shortened with their own options (fewer iterations,
starts or frames); --full runs them as written. Commands that need ../shared data are skipped with
a message when the data are absent.
"""

import argparse
import glob
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile

# Options that keep a documented run short; the run must still parse its config and write its
# files. optimize may then stop short of its tolerances (exit 1, files written).
SHORTEN = {
    "optimize": (["--max-iterations", "20"], {0, 1}),
    "excite": (["--max-iterations", "3", "--starts", "1"], {0}),
    "calibrate": (["--frames", "30", "--no-video"], {0}),
    "identify": ([], {0}),
    "dynamics": (["--time", "0.5,0.7"], {0}),
}


def extract(root):
    """(file, line, command) for every motid command in a code block, continuations joined."""
    files = [os.path.join(root, "README.md")] + sorted(glob.glob(os.path.join(root, "docs", "*.md")))
    commands = []
    for path in files:
        with open(path, encoding="utf-8") as f:
            lines = f.read().split("\n")
        in_block = False
        output_block = False  # ```text blocks show what a command prints
        i = 0
        while i < len(lines):
            text = lines[i].strip()
            if text.startswith("```"):
                in_block = not in_block
                output_block = in_block and text[3:].strip() == "text"
            elif in_block and not output_block:
                words = text.split(maxsplit=1)
                if words and (words[0] == "motid" or words[0].endswith("/motid")):
                    start = i
                    while text.endswith("\\") and i + 1 < len(lines):
                        i += 1
                        text = text[:-1].rstrip() + " " + lines[i].strip()
                    commands.append((os.path.relpath(path, root), start + 1, text))
            i += 1
    return commands


def strip_comment(text):
    return re.sub(r"\s+#.*$", "", text)


def is_synopsis(text):
    return bool(re.search(r"\[|\||\.\.\.|\b(CONFIG|SUB|MODEL|IN|OUT|DIR|FILE|LIST|N|F|T0)\b", text))


def shared_dir(root):
    env = os.environ.get("MOTID_SHARED")
    return env if env else os.path.normpath(os.path.join(root, "..", "shared"))


def needs_shared(args, root):
    """True if an argument, or a config file named by one, refers to ../shared."""
    for a in args:
        if "../shared" in a:
            return True
        path = os.path.join(root, a)
        if a.endswith((".yaml", ".xml")) and os.path.isfile(path):
            with open(path, encoding="utf-8") as f:
                if "../shared" in f.read():
                    return True
    return False


def check_synopsis(motid, text, root):
    words = strip_comment(text).split()
    sub = words[1] if len(words) > 1 and not words[1].startswith("-") else None
    if sub in (None, "SUB"):
        cmd = [motid, "--help"]
    else:
        cmd = [motid, sub, "--help"]
    p = subprocess.run(cmd, cwd=root, capture_output=True, text=True, timeout=60)
    if p.returncode != 0:
        return "'%s' exited with %d: %s" % (" ".join(cmd[1:]), p.returncode, p.stderr.strip())
    if sub in (None, "SUB"):
        return None
    missing = [o for o in re.findall(r"(?<![\w-])(--[a-z][a-z0-9-]*)", text) if o not in p.stdout]
    if missing:
        return "options not in 'motid %s --help': %s" % (sub, ", ".join(missing))
    return None


def run_command(motid, text, root, tmp, full):
    args = shlex.split(strip_comment(text))
    args[0] = motid
    sub = args[1] if len(args) > 1 else ""
    if needs_shared(args, root) and not os.path.isdir(shared_dir(root)):
        return "skip", "needs %s, which is absent" % shared_dir(root)
    for k in range(len(args) - 1):  # outputs go to the temporary folder
        if args[k] in ("--out", "--output"):
            args[k + 1] = os.path.join(tmp, args[k + 1])
    accepted = {0}
    if not full and sub in SHORTEN:
        extra, accepted = SHORTEN[sub]
        args += extra
    timeout = 3600 if full else 600
    p = subprocess.run(args, cwd=root, capture_output=True, text=True, timeout=timeout)
    if p.returncode not in accepted:
        tail = "\n".join(p.stderr.strip().split("\n")[-5:])
        return "fail", "exit %d:\n%s" % (p.returncode, tail)
    out = p.stdout
    if out.lstrip().startswith(("{", "[")):
        if not out.endswith("\n"):
            return "fail", "the JSON on stdout does not end with a newline"
        try:
            json.loads(out)
        except ValueError as e:
            return "fail", "stdout is not valid JSON: %s" % e
    return "pass", ""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--motid", required=True)
    ap.add_argument("--root", required=True)
    ap.add_argument("--full", action="store_true")
    ap.add_argument("--list", action="store_true")
    a = ap.parse_args()
    motid = os.path.abspath(a.motid)
    root = os.path.abspath(a.root)
    commands = extract(root)
    if a.list:
        for f, line, text in commands:
            print("%s:%d: %s%s" % (f, line, "[synopsis] " if is_synopsis(text) else "", text))
        return 0
    if len(commands) < 10:
        print("only %d motid commands found in the docs; the extraction is broken" % len(commands))
        return 1
    failures = 0
    counts = {"pass": 0, "skip": 0, "fail": 0}
    with tempfile.TemporaryDirectory(prefix="motid_docs_") as tmp:
        for f, line, text in commands:
            where = "%s:%d" % (f, line)
            # The docs write the binary as build/apps/motid/motid (README) or motid (docs/).
            if is_synopsis(text):
                why = check_synopsis(motid, text, root)
                status = "fail" if why else "pass"
            else:
                status, why = run_command(motid, text, root, tmp, a.full)
            counts[status] += 1
            print("%s %s: %s%s" % (status.upper(), where, text, ("\n    " + why) if why else ""))
            sys.stdout.flush()
    print("%d commands: %d passed, %d skipped, %d failed" %
          (len(commands), counts["pass"], counts["skip"], counts["fail"]))
    return 1 if counts["fail"] else 0


if __name__ == "__main__":
    sys.exit(main())
