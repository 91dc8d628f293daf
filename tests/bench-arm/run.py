#!/usr/bin/env python3
"""The ARM cost benchmark: runs stride-arm-probe under qemu-arm with the project's instruction
counting plugin, checks the counter against the calibration loop, prints a table of guest
instructions per call with the estimated time on the HIT-2's board, writes them as JSON, and
fails when a call exceeds its budget.

  run.py --build-dir build/armel [--budgets budgets.json] [--json OUT] [--markdown]
         [--results FILE] [PREFIX...]
  (or --qemu qemu-arm --plugin libstride_insn_count.so --probe stride-arm-probe --frames DIR)

Counts are of the region between the markers less the empty region's (the markers' own
instructions). A call repeated in a region (reps > 1) reports its mean per rep; a call made in
many regions (the loop's ticks) reports the mean and the largest. The budget check takes the
largest. --results FILE writes the table as FILE's section "## ARM cost" (replaced in place, or
appended), with the command that made it.
"""
import argparse
import fnmatch
import json
import os
import shlex
import subprocess
import sys
import tempfile
import textwrap

CALIBRATION = "calibration"
SECTION = "## ARM cost"
SMALL, LARGE = 1000, 100000  # the probe's calibration loop turns, 2 n + 1 instructions each


def fail(msg):
    print(f"run.py: {msg}", file=sys.stderr)
    sys.exit(1)


def run_probe(a, prefixes):
    with tempfile.TemporaryDirectory() as tmp:
        counts_path = os.path.join(tmp, "counts")
        cmd = [a.qemu, "-plugin", f"{a.plugin},out={counts_path}", a.probe, "--frames", a.frames]
        if prefixes:  # the calibration always runs: every count is checked against it
            cmd += [CALIBRATION] + prefixes
        proc = subprocess.run(cmd, capture_output=True, text=True)
        if proc.returncode != 0:
            fail(f"probe failed ({proc.returncode}): {' '.join(cmd)}\n{proc.stderr.strip()}")
        try:
            counts = [int(line) for line in open(counts_path).read().split()]
        except (OSError, ValueError) as e:
            fail(f"plugin output {counts_path}: {e}")
    lines = [json.loads(line) for line in proc.stdout.splitlines() if line.startswith("{")]
    if len(lines) != len(counts):
        fail(f"{len(lines)} probe regions but {len(counts)} plugin counts: "
             "is the plugin loaded and are the markers' symbols in the probe?")
    return [dict(line, count=c) for line, c in zip(lines, counts)]


def calibrate(regions):
    cal = {r["call"]: r["count"] for r in regions if r["call"].startswith(CALIBRATION + "/")}
    try:
        empty, small, large = (cal["calibration/empty"], cal[f"calibration/loop_{SMALL}"],
                               cal[f"calibration/loop_{LARGE}"])
    except KeyError as e:
        fail(f"calibration region {e} missing")
    # The loop of n turns is 2 n + 1 instructions, plus its call's few (load n, branch).
    if large - small != 2 * (LARGE - SMALL):
        fail(f"counter check failed: loop {LARGE} - loop {SMALL} = {large - small}, "
             f"expected {2 * (LARGE - SMALL)}")
    setup = small - empty - (2 * SMALL + 1)
    if not 0 <= setup <= 8:
        fail(f"counter check failed: loop {SMALL} counts {small - empty}, expected "
             f"{2 * SMALL + 1} and a call's few")
    return empty, setup


def summarise(regions, overhead):
    calls, order = {}, []
    for r in regions:
        if r["call"].startswith(CALIBRATION + "/"):
            continue
        per_rep = (r["count"] - overhead) / max(1, r["reps"])
        c = calls.get(r["call"])
        if c is None:
            c = calls[r["call"]] = {"call": r["call"], "regions": 0, "sum": 0.0, "max": 0.0,
                                    "result": r["result"]}
            order.append(r["call"])
        c["regions"] += 1
        c["sum"] += per_rep
        c["max"] = max(c["max"], per_rep)
        if r["result"]:
            c["result"] = r["result"]
    out = []
    for name in order:
        c = calls[name]
        out.append({"call": name, "regions": c["regions"],
                    "instructions": round(c["sum"] / c["regions"]), "max_instructions":
                    round(c["max"]), "result": c["result"]})
    return out


def budget_of(budgets, call):
    for pattern, limit in budgets:
        if fnmatch.fnmatchcase(call, pattern):
            return limit
    return None


def write_section(path, lines):
    """Replaces (or appends) the SECTION of the Markdown file `path`, up to the next '## ' or
    the next '<!-- ' marker line (another script's block, e.g. compare-engines.py's)."""
    try:
        text = open(path).read()
    except OSError as e:
        fail(f"--results {path}: {e}")
    body = "\n".join(lines) + "\n"
    start = text.find("\n" + SECTION + "\n")
    if start < 0:
        text = text.rstrip("\n") + "\n\n" + body
    else:
        ends = [e for e in (text.find("\n## ", start + 1), text.find("\n<!-- ", start + 1)) if e >= 0]
        end = min(ends) if ends else -1
        text = text[:start + 1] + body + (text[end:] if end >= 0 else "")
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)


def human(n):
    return f"{n / 1e6:.2f} M" if n >= 1e6 else (f"{n / 1e3:.1f} k" if n >= 1e3 else str(n))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build-dir", help="the armel tree: the plugin, probe and frames in it")
    ap.add_argument("--qemu", default="qemu-arm")
    ap.add_argument("--plugin")
    ap.add_argument("--probe")
    ap.add_argument("--frames")
    ap.add_argument("--budgets", help="budget file (JSON); without it nothing is checked")
    ap.add_argument("--json", help="write the results here")
    ap.add_argument("--markdown", action="store_true", help="print the table as Markdown")
    ap.add_argument("--results", help="write the table as this Markdown file's ARM section")
    ap.add_argument("prefixes", nargs="*", help="calls to run (name prefixes; default all)")
    a = ap.parse_args()
    if a.build_dir:
        a.plugin = a.plugin or os.path.join(a.build_dir, "tests/bench-arm/libstride_insn_count.so")
        a.probe = a.probe or os.path.join(a.build_dir, "bin/stride-arm-probe")
        a.frames = a.frames or os.path.join(a.build_dir, "tests/bench-arm/frames")
    for flag, value in (("--plugin", a.plugin), ("--probe", a.probe), ("--frames", a.frames)):
        if not value:
            fail(f"{flag} (or --build-dir) is required")
        if not os.path.exists(value):
            fail(f"{flag} {value}: not found (build the armel tree: make armel)")

    clock_mhz, cpi, budgets = 400.0, 1.3, []
    if a.budgets:
        try:
            doc = json.load(open(a.budgets))
            clock_mhz = float(doc["clock_mhz"])
            cpi = float(doc["cycles_per_instruction"])
            budgets = [(b["call"], int(b["max_instructions"])) for b in doc["budgets"]]
        except (OSError, ValueError, KeyError, TypeError) as e:
            fail(f"{a.budgets}: {e}")

    regions = run_probe(a, a.prefixes)
    overhead, setup = calibrate(regions)
    calls = summarise(regions, overhead)
    if not calls:
        fail(f"no call matches {a.prefixes}")

    over = []
    for c in calls:
        c["ms"] = round(c["instructions"] * cpi / (clock_mhz * 1e3), 3)
        c["max_ms"] = round(c["max_instructions"] * cpi / (clock_mhz * 1e3), 3)
        c["budget"] = budget_of(budgets, c["call"])
        if c["budget"] is not None and c["max_instructions"] > c["budget"]:
            over.append(c)

    head = (f"ARM cost: guest instructions under qemu-arm (ARMv5TE soft-float); ms at "
            f"{clock_mhz:g} MHz and {cpi:g} cycles per instruction (a lower bound on an ARM9)")
    rows = [("call", "instructions", "max", "~ms", "budget", "result")]
    for c in calls:
        rows.append((c["call"], human(c["instructions"]),
                     human(c["max_instructions"]) if c["regions"] > 1 else "",
                     f"{c['ms']:.3g}" if c["regions"] == 1 else f"{c['ms']:.3g} (max {c['max_ms']:.3g})",
                     human(c["budget"]) if c["budget"] is not None else "-", c["result"]))
    print(head)
    print(f"(counter checked: calibration loop exact; marker overhead {overhead} instructions, "
          f"subtracted)")
    # The Markdown table leaves out the results (the terminal's table and the JSON hold them).
    markdown = ["| call | instructions | ~ms | budget |", "|---|---|---|---|"]
    for r in rows[1:]:
        count = r[1] + (f" (max {r[2]})" if r[2] else "")
        markdown.append(f"| `{r[0]}` | {count} | {r[3]} | {r[4]} |")
    if a.results:
        command = "python3 tests/bench-arm/run.py " + " ".join(
            shlex.quote(x) for x in sys.argv[1:])
        about = textwrap.fill(
            f"Guest instructions per call of the core, counted under qemu-arm (armel tree: "
            f"ARMv5TE, soft float) as `make bench-arm` does (`docs/bench-arm.md`); ~ms at "
            f"{clock_mhz:g} MHz and {cpi:g} cycles per instruction, a lower bound on the "
            f"HIT-2's ARM920T. The loop's ticks are means (max beside). Written by", 100)
        write_section(a.results, [SECTION, "", about, "", "    " + command, ""] + markdown)
    if a.markdown:
        print("\n".join(markdown))
    else:
        widths = [max(len(r[i]) for r in rows) for i in range(5)]
        for r in rows:
            print("  ".join(v.ljust(widths[i]) if i < 5 else v for i, v in enumerate(r)))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"clock_mhz": clock_mhz, "cycles_per_instruction": cpi,
                       "marker_overhead_instructions": overhead, "calls": calls}, f, indent=1)
            f.write("\n")
    for c in over:
        print(f"run.py: {c['call']}: {c['max_instructions']} instructions, over its budget of "
              f"{c['budget']} ({a.budgets})", file=sys.stderr)
    sys.exit(1 if over else 0)


if __name__ == "__main__":
    main()
