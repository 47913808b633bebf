# SPDX-License-Identifier: GPL-3.0-or-later
"""long_paragraphs.py LIMIT FILE... -> each paragraph, list item or table cell of the Markdown
files longer than LIMIT characters (code blocks, fenced or indented, aside), one per line as
FILE:LINE: its length and its start."""
import re
import sys


def blocks(lines):
    """(first line number, text) of each paragraph or list item, and each table cell."""
    para, start, fence, code = [], 0, False, False
    for i, line in enumerate(lines + [""]):
        # an indented code block: four spaces after a blank line, up to the next blank line
        if not para and line.startswith("    ") and not fence:
            code = True
        if code:
            code = bool(line.strip())
            continue
        item = re.match(r"^\s*([-*+]|\d+\.)\s", line) or line.startswith("#")
        if line.startswith("```") or fence or not line.strip() or line.startswith("|") or item:
            if para:
                yield start, " ".join(x.strip() for x in para)
            para = []
        if line.startswith("```"):
            fence = not fence
            continue
        if fence or not line.strip():
            continue
        if line.startswith("|"):
            for cell in line.strip().strip("|").split("|"):
                yield i, cell.strip()
            continue
        if not para:
            start = i
        para.append(line)


limit = int(sys.argv[1])
for path in sys.argv[2:]:
    with open(path, encoding="utf-8") as f:
        lines = f.read().split("\n")
    for at, text in blocks(lines):
        if len(text) > limit:
            print(f"{path}:{at + 1}: {len(text)} characters: {text[:60]}...")
