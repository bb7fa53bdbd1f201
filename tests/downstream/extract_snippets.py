"""Writes every ```cpp block of a Markdown file to OUT/snippet_N.cpp (each a
complete program). usage: extract_snippets.py README.md OUT"""
import os
import sys

src, out = sys.argv[1], sys.argv[2]
os.makedirs(out, exist_ok=True)
blocks, current = [], None
for line in open(src):
    if current is None and line.strip() == "```cpp":
        current = []
    elif current is not None and line.strip() == "```":
        blocks.append("".join(current))
        current = None
    elif current is not None:
        current.append(line)
for k, b in enumerate(blocks, 1):
    open(os.path.join(out, "snippet_%d.cpp" % k), "w").write(b)
print("%d C++ snippets from %s" % (len(blocks), src))
