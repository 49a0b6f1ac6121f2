#!/usr/bin/env python3
"""The layering rules of docs/architecture.md, checked from the build's own
compile commands, so that what is checked is what the compiler is given.

1. Outside plugins/<p>/, no translation unit has the plugin's private folder
   on its include path: tools, examples, the SDK, the loader and the other
   plugins see only plugins/<p>/include/. White-box unit tests and fuzzers
   (tests/unit, tests/fuzz, tests/benchmarks) may, through the target
   undertow_<p>_internals, and are listed apart.
2. The plugin SDK (sdk/) and the loader (loader/) see no plugin and no tool.
3. Plugins see no tool.
4. No source file anywhere names a path into a plugin or a tool with "../".

Usage: check_layout.py SOURCE_DIR BUILD_DIR
"""
import json
import os
import re
import shlex
import sys

src, build = (os.path.realpath(a) for a in sys.argv[1:3])
commands = json.load(open(os.path.join(build, "compile_commands.json")))
plugins = sorted(d for d in os.listdir(os.path.join(src, "plugins"))
                 if os.path.isdir(os.path.join(src, "plugins", d)))
white_box = ("tests/unit/", "tests/fuzz/", "tests/benchmarks/")
failures, white_box_uses = [], set()


def rel(path):
    return os.path.relpath(os.path.realpath(path), src)


def include_dirs(entry):
    args = entry.get("arguments") or shlex.split(entry["command"])
    dirs, i = [], 0
    while i < len(args):
        a = args[i]
        for flag in ("-I", "-isystem", "-iquote"):
            if a == flag and i + 1 < len(args):
                dirs.append(args[i + 1]); i += 1; break
            if a.startswith(flag) and len(a) > len(flag):
                dirs.append(a[len(flag):]); break
        i += 1
    return [rel(os.path.join(entry["directory"], d)) for d in dirs]


checked = 0
for entry in commands:
    tu = rel(os.path.join(entry["directory"], entry["file"]))
    if tu.startswith(".."):
        continue  # generated outside the source tree
    checked += 1
    for d in include_dirs(entry):
        for p in plugins:
            private = f"plugins/{p}"
            if d != private and not (d.startswith(private + "/") and not d.startswith(private + "/include")):
                continue
            if tu.startswith(private + "/"):
                continue
            if tu.startswith(white_box):
                white_box_uses.add((tu, d))
                continue
            failures.append(f"{tu}: sees {d}, private to plugin {p}")
        if tu.startswith(("sdk/", "loader/")) and d.startswith(("plugins/", "tools")):
            failures.append(f"{tu}: the SDK and the loader see no plugin or tool, but {d} is on the path")
        if tu.startswith("plugins/") and d.startswith("tools"):
            failures.append(f"{tu}: a plugin sees the tools wing ({d})")

climb = re.compile(r'#\s*include\s+"[^"]*\.\./')
for root, _, files in os.walk(src):
    if "/build" in root or "/.git" in root:
        continue
    for f in files:
        if f.endswith((".cpp", ".hpp", ".h", ".c")):
            path = os.path.join(root, f)
            for n, line in enumerate(open(path, errors="replace"), 1):
                if climb.search(line):
                    failures.append(f"{rel(path)}:{n}: includes through '../': {line.strip()}")

if checked < 50:
    failures.append(f"only {checked} translation units in compile_commands.json: is it this build's?")
print(f"layout: {checked} translation units checked; {len(white_box_uses)} white-box test units "
      f"see a plugin's private folder through undertow_<plugin>_internals")
for f in failures:
    print("layout violation:", f)
sys.exit(1 if failures else 0)
