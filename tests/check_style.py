#!/usr/bin/env python3
"""Style checks of `make test`: every C++ file is as clang-format (.clang-format) writes it, and no line of
C++ or CMake source is longer than 120 bytes (a multi-byte character counts as its bytes)."""
import subprocess
import sys
from pathlib import Path

root = Path(__file__).resolve().parent.parent


def listed(*patterns):
    """Tracked files matching the patterns (or, outside a git checkout, the tree without build/)."""
    try:
        out = subprocess.check_output(["git", "ls-files", *patterns], cwd=root, text=True, stderr=subprocess.DEVNULL)
        return out.split()
    except (OSError, subprocess.CalledProcessError):
        found = {str(p.relative_to(root)) for pat in patterns for p in root.rglob(pat.split("/")[-1])}
        return sorted(f for f in found if not f.startswith("build/"))


files = listed("*.cpp", "*.hpp")
failed = False
r = subprocess.run(["clang-format", "--dry-run", "-Werror", *files], cwd=root, capture_output=True, text=True)
if r.returncode != 0:
    print(r.stderr[:4000], file=sys.stderr)
    print("style: files differ from clang-format's output; run `make format`", file=sys.stderr)
    failed = True
for f in files + listed("CMakeLists.txt", "*/CMakeLists.txt"):
    for n, line in enumerate((root / f).read_text(encoding="utf-8").split("\n"), 1):
        if len(line.encode("utf-8")) > 120:
            print(f"{f}:{n}: {len(line.encode('utf-8'))} bytes, expected at most 120", file=sys.stderr)
            failed = True
print(f"style: {len(files)} C++ files checked: {'FAILED' if failed else 'ok'}")
sys.exit(1 if failed else 0)
