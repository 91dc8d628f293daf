#!/usr/bin/env python3
"""Writes, or checks, the generated part of docs/tools.md: each tool's exact --help text.

docs/tools.md is hand-written prose around generated blocks. Each block sits between two markers

    <!-- BEGIN HELP stride-sim marathon -->
    ... a fenced block holding the output of `stride-sim marathon --help` ...
    <!-- END HELP stride-sim marathon -->

and this script rewrites what lies between them; everything outside the markers is kept as is.
A command whose block is missing is appended at the end of the file (move it where it belongs).

Usage (from anywhere; paths default to this checkout):

    scripts/gen-tools-doc.py [--bin build/bin] [--doc docs/tools.md]           # rewrite
    scripts/gen-tools-doc.py --check [--bin build/bin] [--doc docs/tools.md]   # compare

--check exits 1 and prints a unified diff when docs/tools.md is out of date (ctest runs it as
`docs_tools_help`). When a tool's flags change, rebuild and run the script without --check, then
review the diff and commit docs/tools.md. A tool missing from the bin dir (stride-robot when it
is not built) is reported on stderr and its block is left untouched; with no tool at all the
script fails. The source and bin paths are replaced by nothing in the help text, so the
document does not depend on where the checkout lives. Python 3 standard library only.
"""

import argparse
import difflib
import os
import re
import subprocess
import sys

# Every tool and subcommand, in the order of docs/tools.md. A tool with subcommands also has its
# own --help (the list of subcommands).
COMMANDS = [
    ("stride-sim",),
    ("stride-sim", "marathon"),
    ("stride-sim", "motion"),
    ("stride-sim", "compare"),
    ("stride-sim", "stand"),
    ("stride-sim", "render"),
    ("stride-sim", "track"),
    ("stride-vision",),
    ("stride-vision", "classify"),
    ("stride-vision", "segment"),
    ("stride-vision", "goal"),
    ("stride-vision", "line"),
    ("stride-vision", "calibrate"),
    ("stride-vision", "marker"),
    ("stride-gait",),
    ("stride-gait", "generate"),
    ("stride-gait", "check"),
    ("stride-plan",),
    ("stride-servo-emu",),
    ("stride-robot",),
    ("stride-log",),
    ("stride-log", "summary"),
    ("stride-log", "csv"),
    ("stride-log", "plot"),
    ("stride-sweep",),
    ("stride-sweep", "marathon"),
    ("stride-sweep", "motion"),
    ("stride-tune",),
]

BEGIN = "<!-- BEGIN HELP {} -->"
END = "<!-- END HELP {} -->"


def help_text(bin_dir, command, repo_root):
    """The command's --help output, or None when its tool is not in bin_dir."""
    exe = os.path.join(bin_dir, command[0])
    if not os.access(exe, os.X_OK):
        return None
    env = dict(os.environ, LC_ALL="C", COLUMNS="100")
    run = subprocess.run([exe, *command[1:], "--help"], cwd=repo_root, env=env,
                         stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=60)
    text = run.stdout.decode("utf-8", errors="replace")
    if run.returncode != 0:
        raise SystemExit(f"gen-tools-doc: '{' '.join(command)} --help' exited "
                         f"{run.returncode}:\n{text}")
    for path in (os.path.realpath(bin_dir), os.path.abspath(bin_dir), repo_root):
        text = text.replace(path + os.sep, "").replace(path, ".")
    lines = [line.rstrip() for line in text.strip("\n").split("\n")]
    return "\n".join(lines)


def block(command, text):
    name = " ".join(command)
    return "\n".join([BEGIN.format(name), "```text", f"$ {name} --help", text, "```",
                      END.format(name)])


def render(doc, bin_dir, repo_root):
    """The document with every block regenerated; and the tools that were not found."""
    missing_tools = []
    found = 0
    for command in COMMANDS:
        name = " ".join(command)
        text = help_text(bin_dir, command, repo_root)
        if text is None:
            if command[0] not in missing_tools:
                missing_tools.append(command[0])
            continue
        found += 1
        pattern = re.compile(re.escape(BEGIN.format(name)) + r".*?" + re.escape(END.format(name)),
                             re.S)
        new = block(command, text)
        if pattern.search(doc):
            doc = pattern.sub(lambda _: new, doc, count=1)
        else:
            doc = doc.rstrip("\n") + "\n\n" + new + "\n"
    if found == 0:
        raise SystemExit(f"gen-tools-doc: no tool found in {bin_dir} (build first)")
    return doc, missing_tools


def main():
    repo_root = os.path.dirname(os.path.dirname(os.path.realpath(__file__)))
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--bin", default=os.path.join(repo_root, "build", "bin"),
                        help="directory holding the built tools (default build/bin)")
    parser.add_argument("--doc", default=os.path.join(repo_root, "docs", "tools.md"),
                        help="the document (default docs/tools.md)")
    parser.add_argument("--check", action="store_true",
                        help="do not write; exit 1 with a diff when the document is out of date")
    args = parser.parse_args()

    try:
        with open(args.doc, encoding="utf-8") as f:
            old = f.read()
    except OSError as e:
        raise SystemExit(f"gen-tools-doc: {args.doc}: {e.strerror}")
    new, missing_tools = render(old, args.bin, repo_root)
    for tool in missing_tools:
        print(f"gen-tools-doc: {tool} is not built in {args.bin}: its block is left as it is",
              file=sys.stderr)

    if args.check:
        if new == old:
            return 0
        sys.stdout.writelines(difflib.unified_diff(
            old.splitlines(keepends=True), new.splitlines(keepends=True),
            fromfile=args.doc, tofile=args.doc + " (from --help)"))
        print(f"gen-tools-doc: {args.doc} is out of date; run scripts/gen-tools-doc.py "
              f"--bin {args.bin} and commit it", file=sys.stderr)
        return 1
    if new != old:
        tmp = args.doc + ".tmp"
        with open(tmp, "w", encoding="utf-8") as f:
            f.write(new)
        os.replace(tmp, args.doc)
        print(f"gen-tools-doc: wrote {args.doc}", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
