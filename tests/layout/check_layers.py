#!/usr/bin/env python3
"""The layering rule of docs/ARCHITECTURE.md, checked on the tree.

docs/ARCHITECTURE.md's section "## Layers" lists the stage folders, one per
numbered line ("3. `case/` ..."), lowest first. A file in folder F (under
src/ or include/heron/; a subfolder belongs to its top folder) may include
a header of F itself or of a folder listed before F, never one listed after
it. Every quoted include must name its folder ("heron/case/case.hpp",
"output/csv/file.hpp"): a bare name hides which stage it reaches.

  check_layers.py [--root DIR]   check the tree at DIR (default: this repo)
  check_layers.py --self-test    the check must fail on a crafted upward
                                 include and on a bare one in a copy of it

Exit status 0 when the tree keeps the rule, 1 with one line per crossing.
"""
import argparse
import os
import re
import shutil
import subprocess
import sys
import tempfile

INCLUDE = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)
LAYER = re.compile(r"^\d+\.\s+`([a-z0-9_]+)/`", re.M)


def layers(root):
    text = open(os.path.join(root, "docs", "ARCHITECTURE.md"), encoding="utf-8").read()
    start = text.find("\n## Layers")
    if start < 0:
        sys.exit("check_layers: docs/ARCHITECTURE.md has no '## Layers' section")
    end = text.find("\n## ", start + 1)
    names = LAYER.findall(text[start:end if end > 0 else len(text)])
    if not names:
        sys.exit("check_layers: the '## Layers' section lists no `folder/`")
    return names


def source_files(root):
    for top in ("src", os.path.join("include", "heron")):
        base = os.path.join(root, top)
        for dirpath, _, names in os.walk(base):
            for name in sorted(names):
                if name.endswith((".cpp", ".hpp", ".h")):
                    path = os.path.join(dirpath, name)
                    yield os.path.relpath(path, base), path


def folder_of_file(relative):
    parts = relative.split(os.sep)
    return parts[0] if len(parts) > 1 else None  # None: a top-level file


def folder_of_include(name):
    parts = name.split("/")
    if parts[0] == "heron":
        parts = parts[1:]
    return parts[0] if len(parts) > 1 else None


def check(root):
    order = layers(root)
    rank = {name: i for i, name in enumerate(order)}
    problems = []
    for relative, path in source_files(root):
        folder = folder_of_file(relative)
        shown = os.path.relpath(path, root)
        if folder is not None and folder not in rank:
            problems.append(f"{shown}: folder {folder}/ is not in docs/ARCHITECTURE.md's layer list")
            continue
        text = open(path, encoding="utf-8").read()
        for match in INCLUDE.finditer(text):
            line = text.count("\n", 0, match.start()) + 1
            name = match.group(1)
            target = folder_of_include(name)
            if target is None:
                problems.append(f"{shown}:{line}: #include \"{name}\" names no stage folder")
            elif target not in rank:
                problems.append(f"{shown}:{line}: #include \"{name}\": {target}/ is not in the layer list")
            elif folder is not None and rank[target] > rank[folder]:
                problems.append(f"{shown}:{line}: {folder}/ includes \"{name}\" of {target}/, a later layer "
                                f"({folder}/ may include {', '.join(n + '/' for n in order[:rank[folder] + 1])})")
    return problems


def self_test(root):
    """The check on a copy of the tree with one crafted crossing each."""
    ok = True
    order = layers(root)
    with tempfile.TemporaryDirectory() as tmp:
        for part in ("src", "include", "docs"):
            shutil.copytree(os.path.join(root, part), os.path.join(tmp, part))
        if check(tmp):
            print("self-test: the unmodified copy already fails")
            return False
        lowest, highest = order[0], order[-1]
        victim = next(p for r, p in source_files(tmp) if folder_of_file(r) == lowest and p.endswith(".cpp"))
        for crafted, expect in ((f'#include "heron/{highest}/anything.hpp"\n', "a later layer"),
                                ('#include "anything.hpp"\n', "names no stage folder")):
            original = open(victim).read()
            open(victim, "w").write(original + crafted)
            found = check(tmp)
            open(victim, "w").write(original)
            if not any(expect in p and os.path.basename(victim) in p for p in found):
                print(f"self-test: {crafted.strip()} in {victim} was not reported ({found})")
                ok = False
    return ok


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--root", default=os.path.normpath(os.path.join(os.path.dirname(__file__), "..", "..")))
    parser.add_argument("--self-test", action="store_true")
    args = parser.parse_args()
    if args.self_test:
        ok = self_test(args.root)
        print("check_layers self-test:", "passed" if ok else "FAILED")
        return 0 if ok else 1
    problems = check(args.root)
    for p in problems:
        print(p)
    print(f"check_layers: {len(problems)} crossing(s) in {sum(1 for _ in source_files(args.root))} files")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
