#!/usr/bin/env python3
"""Regenerates the parameter tables in docs/ from the plugins' own declarations.

A table sits between '<!-- aolab plugins --markdown ID -->' and '<!-- end -->'; everything in
between is replaced by what `aolab plugins --markdown ID` prints. Usage: update-docs.py [AOLAB]
"""
import pathlib
import re
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parent.parent
aolab = sys.argv[1] if len(sys.argv) > 1 else str(root / "build" / "aolab")
block = re.compile(r"(<!-- aolab plugins --markdown (\w+) -->\n)(.*?)(<!-- end -->)", re.S)

for page in sorted((root / "docs").rglob("*.md")):
    text = page.read_text()
    def table(match):
        generated = subprocess.run([aolab, "plugins", "--markdown", match.group(2)], check=True,
                                   capture_output=True, text=True).stdout
        return match.group(1) + generated + match.group(4)
    updated = block.sub(table, text)
    if updated != text:
        page.write_text(updated)
        print(f"updated {page.relative_to(root)}")
