"""Shared by the Python tests: the command, the plotting script and PNG checks."""

import os
import struct
import subprocess
import sys

SOURCE = os.environ["MORPHPLAN_SOURCE_DIR"]
CLI = os.environ["MORPHPLAN_CLI"]
PLOTS = os.path.join(SOURCE, "python", "morphplan", "plots.py")


def run(args, env=None, timeout=600):
    """Runs a program; returns (exit code, stdout, stderr)."""
    full = dict(os.environ, **(env or {}))
    r = subprocess.run(args, capture_output=True, text=True, timeout=timeout, env=full)
    return r.returncode, r.stdout, r.stderr


def cli(*args, env=None):
    return run([CLI, *args], env=env)


def plots(directory, *extra):
    """python3 -m morphplan.plots DIR."""
    return run([sys.executable, "-m", "morphplan.plots", directory, *extra])


def png_size(path):
    """(width, height) of a PNG file; AssertionError when it is not a non-empty PNG."""
    with open(path, "rb") as f:
        head = f.read(24)
    assert os.path.getsize(path) > 1000, f"{path}: suspiciously small"
    assert head[:8] == b"\x89PNG\r\n\x1a\n", f"{path}: not a PNG"
    return struct.unpack(">II", head[16:24])
