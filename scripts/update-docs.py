#!/usr/bin/env python3
"""Regenerates the parts of README.md and docs/ made from declarations: the plugins' parameter
tables and the commands' options.

A generated part sits between '<!-- aolab ARGS -->' and '<!-- end -->'; everything in between is
replaced by what `aolab ARGS` prints: `plugins --markdown ID` (a plugin's parameters),
`--help-markdown` (every command's options), `--help-summary-markdown` (the commands).
Usage: update-docs.py [AOLAB]
"""
import pathlib
import re
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parent.parent
aolab = sys.argv[1] if len(sys.argv) > 1 else str(root / "build" / "aolab")
block = re.compile(r"(<!-- aolab ([-\w ]+) -->\n)(.*?)(<!-- end -->)", re.S)

for page in [root / "README.md"] + sorted((root / "docs").rglob("*.md")):
    text = page.read_text()
    def table(match):
        generated = subprocess.run([aolab] + match.group(2).split(), check=True,
                                   capture_output=True, text=True).stdout
        return match.group(1) + generated + match.group(4)
    updated = block.sub(table, text)
    if updated != text:
        page.write_text(updated)
        print(f"updated {page.relative_to(root)}")
