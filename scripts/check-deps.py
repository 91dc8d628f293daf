#!/usr/bin/env python3
"""The dependency gate: fails when a part of the tree includes a header of a part it must not use.

Usage: check-deps.py ROOT

The core's parts (include/stride/PART/ and src/PART/) may include the headers of the parts they
depend on, directly or through another part, and the top-level core headers (config.h, status.h,
joints.h); nothing else. The graph, one way only:

    vision, gait, planner, hal   leaves, on math (header-only)
    decision                     vision, planner
    marathon                     decision, gait, hal
    host/                        the core
    sim/, tools/                 host (and so the core); sim never uses tools, nor tools sim
                                 (but for the C3024 emulator, sim/c3024, which is a simulated device)

The core never includes the host library; host never includes sim/ or tools/.
"""
import pathlib
import re
import sys

CORE_DEPENDS = {
    "math": [],
    "vision": ["math"],
    "gait": ["math"],
    "planner": ["math"],
    "hal": ["math"],
    "decision": ["vision", "planner"],
    "marathon": ["decision", "gait", "hal"],
}
SOURCE_SUFFIXES = {".h", ".hpp", ".cpp", ".cc"}
INCLUDE = re.compile(r'^\s*#\s*include\s*[<"]([^>"]+)[>"]')


def closure(part):
    """Every core part `part` may use: itself and what it depends on, transitively."""
    seen, todo = set(), [part]
    while todo:
        p = todo.pop()
        if p not in seen:
            seen.add(p)
            todo.extend(CORE_DEPENDS[p])
    return seen


def includes(path):
    for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
        m = INCLUDE.match(line)
        if m:
            yield number, m.group(1)


def sources(directory):
    if directory.is_dir():
        for path in sorted(directory.rglob("*")):
            if path.suffix in SOURCE_SUFFIXES and path.is_file():
                yield path


def check_core(root, part, violations):
    allowed = closure(part)
    for directory in (root / "include" / "stride" / part, root / "src" / part):
        for path in sources(directory):
            for number, header in includes(path):
                m = re.match(r"stride/([a-z0-9_]+)/", header)
                if m and m.group(1) not in allowed:
                    violations.append(f"{path.relative_to(root)}:{number}: core part '{part}' "
                                      f"includes '{header}' (it may use {sorted(allowed)})")


def check_layer(root, layer, forbidden, violations):
    for path in sources(root / layer):
        for number, header in includes(path):
            for prefix, why in forbidden:
                if re.match(prefix, header):
                    violations.append(f"{path.relative_to(root)}:{number}: {layer}/ includes "
                                      f"'{header}' ({why})")


def main():
    if len(sys.argv) != 2:
        print("usage: check-deps.py ROOT", file=sys.stderr)
        return 2
    root = pathlib.Path(sys.argv[1]).resolve()
    violations = []
    parts = 0
    for part in CORE_DEPENDS:
        if (root / "include" / "stride" / part).is_dir() or (root / "src" / part).is_dir():
            parts += 1
            check_core(root, part, violations)
    # Parts the graph does not know are violations too: a new part must be placed in it.
    for base in (root / "include" / "stride", root / "src"):
        if base.is_dir():
            for child in sorted(base.iterdir()):
                if child.is_dir() and child.name not in CORE_DEPENDS:
                    violations.append(f"{child.relative_to(root)}: a core part the dependency "
                                      "graph does not name (scripts/check-deps.py)")
    core_forbidden = [(r"stride/host/", "the core never uses the host library")]
    for directory in ("include", "src"):
        check_layer(root, directory, core_forbidden, violations)
    check_layer(root, "host", [(r"(sim|tools)/", "host never uses sim/ or tools/"),
                               (r"(track|render|robot|world|marathon)/", "host never uses sim/")],
                violations)
    check_layer(root, "tools", [(r"(track|render|robot|world|marathon)/",
                                 "tools never use the simulator")], violations)
    if violations:
        print("check-deps: includes against the dependency graph:", file=sys.stderr)
        for v in violations:
            print("  " + v, file=sys.stderr)
        return 1
    print(f"check-deps: {parts} core parts, host/, sim/ and tools/ follow the dependency graph")
    return 0


if __name__ == "__main__":
    sys.exit(main())
