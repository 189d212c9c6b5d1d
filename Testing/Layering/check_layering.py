#!/usr/bin/env python3
"""The layering of pqmesh's sources (Documentation/architecture.md), checked on every #include.

Usage: check_layering.py SOURCE_DIR FOLDER:DEP,DEP ... [--apps] [--max-request-data N]

- Filters/Core: no VTK, Qt or app header; a Core file includes Core headers by their folder
  ("Mesh/TriangleMesh.h"), only from its own folder and the folders its CMakeLists.txt lists
  (pqmesh_core_folder's DEPENDS; the FOLDER:DEPS arguments), and only headers that exist.
- Filters (the VTK module): nothing from Rendering or Apps.
- Rendering: nothing from Apps.
- Apps (with --apps): only the public headers of Filters (not its PRIVATE_HEADERS).
- Every vtkPQ*::RequestData in Filters is at most N lines long (a wrapper fetches arrays, calls
  one Core entry and stores arrays).
Prints every violation with its file and line; exits 1 if there is any.
"""
import os
import re
import sys

INCLUDE = re.compile(r'^\s*#\s*include\s*([<"])([^">]+)[">]')


def sources(root, folder):
    for base, _, files in os.walk(os.path.join(root, folder)):
        for name in sorted(files):
            if name.endswith((".h", ".cxx", ".txx")):
                yield os.path.join(base, name)


def includes(path):
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            m = INCLUDE.match(line)
            if m:
                yield number, m.group(1), m.group(2)


def private_headers(root):
    """Filters' PRIVATE_HEADERS from its CMakeLists.txt."""
    with open(os.path.join(root, "Filters", "CMakeLists.txt"), encoding="utf-8") as f:
        text = f.read()
    m = re.search(r"PRIVATE_HEADERS([^)]*)\)", text)
    return set(m.group(1).split()) if m else set()


def names_in(root, folder):
    return {os.path.basename(p) for p in sources(root, folder) if p.endswith(".h")}


def request_data_lengths(path):
    """(line, length) of each RequestData definition in `path`."""
    with open(path, encoding="utf-8") as f:
        lines = f.readlines()
    for i, line in enumerate(lines):
        if re.match(r"^int vtkPQ\w+::RequestData\(", line):
            depth, started = 0, False
            for j in range(i, len(lines)):
                depth += lines[j].count("{") - lines[j].count("}")
                started = started or "{" in lines[j]
                if started and depth == 0:
                    yield i + 1, j - i + 1
                    break


def main(argv):
    root = argv[1]
    limit = None
    check_apps = False
    graph = {}
    args = argv[2:]
    while args:
        arg = args.pop(0)
        if arg == "--apps":
            check_apps = True
            continue
        if arg == "--max-request-data":
            limit = int(args.pop(0))
            continue
        name, _, deps = arg.partition(":")
        graph[name] = {d for d in deps.split(",") if d}
    problems = []
    core = os.path.join(root, "Filters", "Core")
    existing = {
        folder: names_in(core, folder) for folder in graph if os.path.isdir(os.path.join(core, folder))
    }
    for folder in sorted(set(os.listdir(core))):
        if os.path.isdir(os.path.join(core, folder)) and folder not in graph:
            problems.append(f"Filters/Core/{folder}: a folder no pqmesh_core_folder() declares")
    for folder, deps in sorted(graph.items()):
        for path in sources(core, folder):
            rel = os.path.relpath(path, root)
            for number, kind, name in includes(path):
                where = f"{rel}:{number}: #include {name}"
                if re.match(r"(vtk|Q[A-Z]|CLI/)", name):
                    problems.append(f"{where}: Core includes no VTK, Qt or CLI header")
                    continue
                if kind != '"':
                    continue
                head, _, header = name.partition("/")
                if not header or head not in graph:
                    problems.append(f"{where}: a Core header is included by its folder, e.g. \"Mesh/TriangleMesh.h\"")
                elif head != folder and head not in deps:
                    problems.append(f"{where}: {folder} may include only {sorted(deps | {folder})}")
                elif header not in existing.get(head, set()):
                    problems.append(f"{where}: no such header in Filters/Core/{head}")
    rendering = names_in(root, "Rendering")
    apps = names_in(root, "Apps")
    private = private_headers(root)
    layers = [
        ("Filters", rendering | apps, "Filters includes nothing from Rendering or Apps"),
        ("Rendering", apps, "Rendering includes nothing from Apps"),
    ]
    if check_apps:
        layers.append(("Apps", private, "Apps include only Filters' public headers"))
    for folder, forbidden, rule in layers:
        for path in sources(root, folder):
            if folder == "Filters" and path.startswith(core + os.sep):
                continue
            rel = os.path.relpath(path, root)
            for number, _, name in includes(path):
                if os.path.basename(name) in forbidden and not (
                    folder == "Apps" and os.path.dirname(path).startswith(os.path.join(root, "Apps"))
                    and os.path.basename(name) in apps and os.path.basename(name) not in private):
                    problems.append(f"{rel}:{number}: #include {name}: {rule}")
    if limit is not None:
        for path in sources(root, "Filters"):
            if path.startswith(core + os.sep):
                continue
            for number, length in request_data_lengths(path):
                if length > limit:
                    problems.append(f"{os.path.relpath(path, root)}:{number}: RequestData is "
                                    f"{length} lines (at most {limit}: fetch arrays, call one Core entry, store arrays)")
    for p in problems:
        print(p)
    print(f"check_layering: {len(problems)} problem(s) in {len(graph)} Core folders, Filters, Rendering, Apps")
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
