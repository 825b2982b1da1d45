#!/usr/bin/env python3
"""Layer check of `make test`: the library's modules depend downwards only. A file's module is its folder
(include/armtraj/<m>/, src/<m>/); an include of "armtraj/<n>/..." (public) or "<n>/..." (private, src/) is an
edge m → n. The check fails on an include of a higher layer, and so on any include cycle between modules."""
import re
import sys
from pathlib import Path

root = Path(__file__).resolve().parent.parent
# Lowest first. "core" is include/armtraj/*.hpp (error, version; the armtraj.hpp entry header is "api").
LAYERS = ["core", "util", "trajectory", "online", "geometry", "robot", "cell", "optim", "scheme", "plan", "experiment", "io", "api"]
RANK = {m: i for i, m in enumerate(LAYERS)}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def module_of(path: Path):
    rel = path.relative_to(root).parts
    if rel[0] == "include":
        if len(rel) == 3:
            return "api" if rel[2] == "armtraj.hpp" else "core"
        return rel[2]
    return rel[1] if len(rel) > 2 else "core"


def target_of(inc: str):
    parts = inc.split("/")
    if parts[0] == "armtraj":
        if len(parts) == 2:
            return "api" if parts[1] == "armtraj.hpp" else "core"
        return parts[1]
    return parts[0] if parts[0] in RANK and len(parts) > 1 else None


failed = False
edges = set()
files = [p for d in ("include", "src") for p in (root / d).rglob("*.[ch]pp")]
for f in files:
    m = module_of(f)
    if m not in RANK:
        print(f"{f.relative_to(root)}: module '{m}' is not in the layer list of tests/check_layers.py", file=sys.stderr)
        failed = True
        continue
    for inc in INCLUDE.findall(f.read_text(encoding="utf-8")):
        n = target_of(inc)
        if n is None or n == m:
            continue
        edges.add((m, n))
        if RANK[n] > RANK[m]:
            print(f"{f.relative_to(root)}: includes {inc}: module {m} must not depend on the higher module {n}",
                  file=sys.stderr)
            failed = True
print(f"layers: {len(files)} files, {len(edges)} module dependencies, order {' < '.join(LAYERS)}: "
      f"{'FAILED' if failed else 'ok'}")
sys.exit(1 if failed else 0)
