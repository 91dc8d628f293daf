#!/usr/bin/env python3
"""The bad-input conformance table (cases.tsv): every case runs one tool on bad input and
checks the contract of docs/tools.md "Exit status and errors": the expected exit code (never a
signal, never a hang), one line on stderr holding the case's key words, and no file destroyed.

Usage: run_cases.py --bin build/bin [--only ID,...] [--report]
--report prints a Markdown table of what each case gave and exits 0 whatever failed (the
before/after table of a change); without it, the run fails on the first case that breaks.

cases.tsv, one case a line, tab-separated (lines starting with # are comments):
  id  exit  words  command  [setup]
- exit: the expected exit status (0 success, 1 bad input, 2 usage).
- words: key words separated by '|'; each must appear (case-insensitive) in the error line, or
  in stdout when exit is 0. '-' for none.
- command: a shell command line; {bin}, {root} (the repository), {data}, {files}
  (tests/badinput/files) and {tmp} (a fresh folder per case) are replaced, here and in words.
- setup: ';'-separated steps run in {tmp} before the command:
    keep:NAME             a file with known contents that must be there, unchanged, after
    fifo:NAME             a named pipe (nothing ever writes to it)
    dir:NAME              a folder
    symlink:NAME:TARGET   a symbolic link
    edit:NAME:SRC:OLD=>NEW   SRC (relative to the repository) with every OLD replaced
    segments:NAME:COUNT   a track of COUNT straight 1 m segments
"""
import argparse
import os
import shutil
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
TIMEOUT_S = 60  # a case still running then is a hang
SENTINEL = b"stride bad-input sentinel: this file must survive\n"


def read_cases(path):
    cases = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            line = line.rstrip("\n")
            if not line.strip() or line.startswith("#"):
                continue
            fields = line.split("\t")
            if len(fields) not in (4, 5):
                sys.exit(f"{path}:{number}: expected 4 or 5 tab-separated fields")
            case_id, code, words, command = fields[:4]
            setup = fields[4] if len(fields) == 5 else ""
            cases.append({"id": case_id, "exit": int(code),
                          "words": [] if words == "-" else words.split("|"),
                          "command": command, "setup": setup, "line": number})
    ids = [c["id"] for c in cases]
    duplicates = {i for i in ids if ids.count(i) > 1}
    if duplicates:
        sys.exit(f"{path}: duplicate case ids {sorted(duplicates)}")
    return cases


def prepare(setup, tmp):
    kept = []
    for step in filter(None, setup.split(";")):
        kind, _, rest = step.partition(":")
        if kind == "keep":
            with open(os.path.join(tmp, rest), "wb") as f:
                f.write(SENTINEL)
            kept.append(rest)
        elif kind == "fifo":
            os.mkfifo(os.path.join(tmp, rest))
        elif kind == "dir":
            os.makedirs(os.path.join(tmp, rest), exist_ok=True)
        elif kind == "symlink":
            name, target = rest.split(":", 1)
            os.symlink(target.replace("{tmp}", tmp), os.path.join(tmp, name))
        elif kind == "edit":
            name, source, change = rest.split(":", 2)
            old, new = change.split("=>", 1)
            with open(os.path.join(ROOT, source), encoding="utf-8") as f:
                text = f.read()
            if old not in text:
                sys.exit(f"setup {step}: '{old}' is not in {source}")
            with open(os.path.join(tmp, name), "w", encoding="utf-8") as f:
                f.write(text.replace(old, new))
        elif kind == "segments":
            name, count = rest.split(":")
            with open(os.path.join(tmp, name), "w", encoding="utf-8") as f:
                f.write("segments:\n" + "  - straight: 1\n" * int(count))
        else:
            sys.exit(f"setup step '{step}': unknown kind")
    return kept


def run_case(case, bin_dir):
    """Returns (ok, what happened)."""
    tmp = tempfile.mkdtemp(prefix=f"stride-bad-{case['id']}-")
    try:
        kept = prepare(case["setup"], tmp)
        def expand(text):
            return (text.replace("{bin}", bin_dir).replace("{root}", ROOT)
                    .replace("{data}", ROOT + "/data").replace("{files}", HERE + "/files")
                    .replace("{tmp}", tmp))

        command = expand(case["command"])
        env = dict(os.environ, LCM_DEFAULT_URL="memq://")
        try:
            p = subprocess.run(command, shell=True, cwd=tmp, env=env, stdin=subprocess.DEVNULL,
                               capture_output=True, timeout=TIMEOUT_S, start_new_session=True)
        except subprocess.TimeoutExpired:
            return False, f"hang (still running after {TIMEOUT_S} s)"
        err = p.stderr.decode(errors="replace")
        out = p.stdout.decode(errors="replace")
        # The shell reports a signal as 128 + N.
        if p.returncode < 0 or p.returncode > 128:
            signal = -p.returncode if p.returncode < 0 else p.returncode - 128
            return False, f"crash (signal {signal}): {err.strip()[-200:]}"
        lines = [l for l in err.splitlines() if l.strip() and ": warning: " not in l]
        first = lines[0] if lines else ""
        problems = []
        if p.returncode != case["exit"]:
            problems.append(f"exit {p.returncode}, expected {case['exit']}")
        if case["exit"] != 0 and len(lines) != 1:
            problems.append(f"{len(lines)} error lines, expected 1")
        text = (first if case["exit"] != 0 else out + err).lower()
        missing = [w for w in map(expand, case["words"]) if w.lower() not in text]
        if missing:
            problems.append("missing key words " + ", ".join(repr(w) for w in missing))
        for name in kept:
            path = os.path.join(tmp, name)
            if os.path.islink(path) or not os.path.isfile(path):
                problems.append(f"{name} destroyed")
                continue
            with open(path, "rb") as f:
                if f.read() != SENTINEL:
                    problems.append(f"{name} overwritten")
        shown = first if case["exit"] != 0 else (out.strip().splitlines() or [""])[0][:120]
        what = f"exit {p.returncode}: {shown}"
        return not problems, what + ("" if not problems else "  [" + "; ".join(problems) + "]")
    finally:
        shutil.rmtree(tmp, ignore_errors=True)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bin", required=True, help="folder of the tools (build/bin)")
    parser.add_argument("--cases", default=os.path.join(HERE, "cases.tsv"))
    parser.add_argument("--only", default="", help="comma-separated case ids")
    parser.add_argument("--report", action="store_true",
                        help="print a Markdown table; exit 0 whatever failed")
    args = parser.parse_args()
    cases = read_cases(args.cases)
    if args.only:
        wanted = set(args.only.split(","))
        cases = [c for c in cases if c["id"] in wanted]
    bin_dir = os.path.abspath(args.bin)
    failed = 0
    if args.report:
        print("| case | expected | result | what happened |\n|---|---|---|---|")
    for case in cases:
        ok, what = run_case(case, bin_dir)
        failed += 0 if ok else 1
        if args.report:
            cell = what.replace("|", "\\|")
            print(f"| {case['id']} | {case['exit']} | {'ok' if ok else 'FAIL'} | {cell} |")
        else:
            print(f"{'ok  ' if ok else 'FAIL'} {case['id']}: {what}")
    print(f"{len(cases) - failed} passed, {failed} failed")
    return 0 if args.report or failed == 0 else 1


if __name__ == "__main__":
    sys.exit(main())
