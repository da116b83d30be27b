#!/usr/bin/env python3
"""Every path named in a comment or a document exists.

Scans the tracked files of the repository (git ls-files): Markdown documents whole,
and the comments of code, CMake, TOML, shell and Python files. A path is a word that
starts with one of the repository's top-level folders (base/, engine/, strategies/, ...)
or names a top-level file; it must exist in the tree, unless it is one a run writes
(a path git ignores: results/quick_look/, results/tournament/, ...), or a pattern (it
holds NAME, <...>, *, {...}). A path outside the repository (../shared, an absolute
path of one machine) is refused too. Prints every miss as FILE:LINE: PATH and exits 1.

    python3 tests/docs/check_paths.py [REPO]
"""

import os
import re
import subprocess
import sys

ROOTS = ("base", "engine", "strategies", "optimizer", "experiments", "cli", "viewer",
         "python", "tests", "results", "docs", "cmake", "pools", ".ci")
TOP_FILES = ("README.md", "CMakeLists.txt", "CMakePresets.json", ".clang-format")
PATH = re.compile(r"(?<![\w./-])((?:%s)/[\w./+-]*[\w/+-]|(?:%s))(?![\w-])" % (
    "|".join(re.escape(r) for r in ROOTS), "|".join(re.escape(f) for f in TOP_FILES)))
OUTSIDE = re.compile(r"(?<![\w.])(\.\./shared/|/work/|/home/|/root/)")
PLACEHOLDER = re.compile(r"NAME|KIND|<|\*|\{|\.\.\.|XXX|FILE|DIR|OUT")

COMMENT = {
    ".h": r"//(.*)|/\*(.*)", ".cc": r"//(.*)|/\*(.*)", ".c": r"//(.*)|/\*(.*)",
    ".js": r"//(.*)|/\*(.*)", ".mjs": r"//(.*)|/\*(.*)",
    ".cmake": r"#(.*)", ".txt": r"#(.*)", ".toml": r"#(.*)", ".sh": r"#(.*)",
    ".py": r"#(.*)", ".supp": r"#(.*)",
}


def texts(path):
    """(line number, text to check) of `path`: every line of a document, the comments
    of code (a docstring's lines count as comments in Python)."""
    ext = os.path.splitext(path)[1]
    with open(path, encoding="utf-8", errors="replace") as f:
        lines = f.read().split("\n")
    if ext == ".md":
        yield from enumerate(lines, 1)
        return
    pattern = COMMENT.get(ext)
    if pattern is None:
        return
    comment = re.compile(pattern)
    in_block = False
    for n, line in enumerate(lines, 1):
        if ext in (".h", ".cc", ".c", ".js", ".mjs"):
            if in_block:
                yield n, line
                in_block = "*/" not in line
                continue
            m = comment.search(line)
            if m:
                yield n, m.group(1) if m.group(1) is not None else m.group(2)
                in_block = m.group(2) is not None and "*/" not in line[m.start():]
        elif ext == ".py" and line.lstrip().startswith(('"""', "'''")) or in_block:
            yield n, line
            quotes = line.count('"""') + line.count("'''")
            in_block = (in_block and quotes == 0) or (not in_block and quotes == 1)
        else:
            m = comment.search(line)
            if m:
                yield n, m.group(1)


def main():
    repo = os.path.abspath(sys.argv[1] if len(sys.argv) > 1 else ".")
    os.chdir(repo)
    files = subprocess.run(["git", "ls-files"], capture_output=True, text=True,
                           check=True).stdout.split("\n")
    misses = []
    candidates = {}
    for path in files:
        if not path or path.startswith("results/") and not path.endswith("README.md"):
            continue  # results' data are outputs, not documents
        if "/node_modules/" in path or "simurosot_sources/" in path:
            continue  # third-party code, and teams written as their authors would
        if not os.path.isfile(path):
            continue
        for n, text in texts(path):
            for m in OUTSIDE.finditer(text):
                misses.append(f"{path}:{n}: names a path outside the repository: "
                              f"{text[m.start():].split()[0]}")
            for m in PATH.finditer(text):
                p = m.group(1).rstrip(".")
                after = text[m.end():m.end() + 1]
                if PLACEHOLDER.search(p) or after in ("*", "<", "{"):
                    continue
                candidates.setdefault(p, []).append(f"{path}:{n}")
    missing = [p for p in candidates if not os.path.exists(p)]
    ignored = set()
    if missing:
        out = subprocess.run(["git", "check-ignore", "--no-index", "--stdin"],
                             input="\n".join(missing), capture_output=True, text=True)
        ignored = set(out.stdout.split("\n"))
    for p in sorted(missing):
        if p in ignored or p.rstrip("/") in ignored:
            continue  # written by a run (results/quick_look/...), never committed
        for where in candidates[p]:
            misses.append(f"{where}: {p} does not exist")
    for m in misses:
        print(m)
    checked = len(candidates)
    if misses:
        print(f"check_paths: {len(misses)} problem(s) among {checked} paths named")
        return 1
    print(f"check_paths: every one of {checked} paths named in comments and documents exists")
    return 0


if __name__ == "__main__":
    sys.exit(main())
