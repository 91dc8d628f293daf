"""What stride-sweep and stride-tune share: finding the binaries and the data, lists on the
command line, bad input, files written whole."""

import argparse
import importlib
import json
import os
import sys

from . import __version__

PACKAGE_DIR = os.path.dirname(os.path.realpath(__file__))


class ArgumentParser(argparse.ArgumentParser):
    """argparse with the tools' rule for a command line it cannot parse: one line on stderr,
    exit 2 (docs/tools.md)."""

    def error(self, message):
        print(f"{self.prog}: {message} (see --help)", file=sys.stderr)
        sys.exit(2)


def add_version(parser, tool):
    parser.add_argument("--version", action="version", version=f"{tool} {__version__}",
                        help="print the version and exit")


class BadInput(Exception):
    """Bad input: the tool prints 'TOOL: message' on one line and exits 1."""


def run_main(tool, main, argv):
    """Runs main(argv) with the tools' exit rule (docs/tools.md): 1 and one line for bad input,
    130 when interrupted."""
    try:
        return main(argv)
    except BadInput as e:
        print(f"{tool}: {e}", file=sys.stderr)
        return 1
    except KeyboardInterrupt:
        print(f"{tool}: interrupted; what had finished is written", file=sys.stderr)
        return 130


def launch(tool, module):
    """The launchers' entry: --version without importing the tool's heavy modules."""
    argv = sys.argv[1:]
    if argv == ["--version"]:
        print(f"{tool} {__version__}")
        sys.exit(0)
    sys.exit(run_main(tool, importlib.import_module(module).main, argv))


def add_cluster_arguments(parser):
    """The cluster flags every tool shares (dask_runner.open_client)."""
    parser.add_argument("--workers", type=int, metavar="N",
                        help="LocalCluster workers, one task each (default: every core)")
    parser.add_argument("--scheduler", metavar="tcp://HOST:8786",
                        help="use a running Dask scheduler instead of a LocalCluster")


def default_bin_dir():
    """Where stride-sim and stride-gait are: beside the tool that runs (build/bin or an
    installed bin/), else the build tree of this checkout."""
    here = os.path.dirname(os.path.abspath(sys.argv[0]))
    for candidate in (here, os.path.join(PACKAGE_DIR, "..", "..", "..", "build", "bin")):
        if os.access(os.path.join(candidate, "stride-sim"), os.X_OK):
            return os.path.abspath(candidate)
    return os.path.abspath(here)


def data_dir():
    """The checkout's data/, or an install's share/stride/data."""
    for candidate in (os.path.join(PACKAGE_DIR, "..", "..", "..", "data"),
                      os.path.join(PACKAGE_DIR, "..", "..", "data")):
        if os.path.isdir(os.path.join(candidate, "robots")):
            return os.path.realpath(candidate)
    return os.path.realpath("data")


def binary(bin_dir, name):
    path = os.path.join(bin_dir, name)
    if not os.access(path, os.X_OK):
        raise BadInput(f"--bin: {path} is not an executable (build it, or pass --bin DIR)")
    return path


def input_file(flag, path):
    """An input file the workers read: it must exist here; absolute, since tasks run in their
    own folders."""
    if not os.path.isfile(path):
        raise BadInput(f"{flag}: {path}: not a file")
    return os.path.abspath(path)


def int_list(flag, text):
    """'0-9', '1,3,5' or '2' as a list of non-negative integers, in the given order."""
    values = []
    for part in text.split(","):
        part = part.strip()
        try:
            if "-" in part:
                low, high = (int(x) for x in part.split("-", 1))
                if low > high:
                    raise ValueError
                values.extend(range(low, high + 1))
            else:
                values.append(int(part))
        except ValueError:
            raise BadInput(f"{flag}: '{part}' is not an integer or a range LOW-HIGH") from None
    if any(v < 0 for v in values):
        raise BadInput(f"{flag}: values must be >= 0")
    return values


def text_list(text):
    return [part.strip() for part in text.split(",") if part.strip()]


def write_whole(path, text):
    """Writes a file through a temporary beside it and a rename: never half a file."""
    tmp = f"{path}.tmp{os.getpid()}"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def print_json(obj):
    print(json.dumps(obj, sort_keys=False))
