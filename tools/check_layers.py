#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: 2026 The Canopy authors
"""Checks the module layering of src/ (docs/architecture.md).

A file in src/<module>/ may include "<other>/..." only when <other> is below
<module>; public headers (include/) must not include anything from src/.
Exits 1 and lists the offending includes otherwise.
"""
import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
BELOW = {
    "util": set(),
    "types": {"util"},
    "script": {"util", "types"},
    "node": {"util", "types", "script"},
    "nodes": {"util", "types", "script", "node"},
    "tree": {"util", "types", "script", "node", "nodes"},
    "xml": {"util", "types", "script", "node", "nodes", "tree"},
    "json": {"util", "types", "script", "node", "nodes", "tree"},
    "loggers": {"util", "types", "script", "node", "nodes", "tree"},
    "groot2": {"util", "types", "script", "node", "nodes", "tree", "json", "loggers"},
    "factory": {"util", "types", "script", "node", "nodes", "tree", "xml", "json"},
}
INCLUDE = re.compile(r'^\s*#\s*include\s+"([a-z_]+)/[^"]+"', re.MULTILINE)


def main() -> int:
    problems = []
    for path in sorted((ROOT / "src").rglob("*")):
        if path.suffix not in (".h", ".cpp"):
            continue
        module = path.relative_to(ROOT / "src").parts[0]
        allowed = BELOW.get(module)
        if allowed is None:
            problems.append(f"{path}: unknown module '{module}' (add it to tools/check_layers.py)")
            continue
        for target in INCLUDE.findall(path.read_text()):
            if target in ("behaviortree_cpp",) or target == module:
                continue
            if target not in allowed:
                problems.append(f"{path.relative_to(ROOT)}: module '{module}' includes '{target}/'")
    for path in sorted((ROOT / "include").rglob("*")):
        if path.is_file():
            for target in INCLUDE.findall(path.read_text()):
                if target != "behaviortree_cpp":
                    problems.append(f"{path.relative_to(ROOT)}: public header includes '{target}/'")
    # JSON stays out of the core headers: they may use json_fwd.hpp only
    # (issue 7), so that including bt_factory.h stays cheap.
    json_allowed = {"json_export.h", "contrib/json.hpp"}
    for path in sorted((ROOT / "include" / "behaviortree_cpp").rglob("*")):
        relative = path.relative_to(ROOT / "include" / "behaviortree_cpp").as_posix()
        if path.is_file() and relative not in json_allowed:
            if re.search(r'#\s*include\s*[<"]nlohmann/json\.hpp[>"]', path.read_text()):
                problems.append(f"include/behaviortree_cpp/{relative}: includes nlohmann/json.hpp")
    for problem in problems:
        print(problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
