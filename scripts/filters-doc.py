#!/usr/bin/env python3
"""Rewrites the generated table in docs/filters.md from `btvol fit --markdown` output."""
import sys

doc, table = sys.argv[1], open(sys.argv[2]).read().strip()
text = open(doc).read()
begin, end = "<!-- fit table begin -->", "<!-- fit table end -->"
head, rest = text.split(begin)
_, tail = rest.split(end)
open(doc, "w").write(head + begin + "\n" + table + "\n" + end + tail)
