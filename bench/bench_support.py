"""What the benchmark scripts share: the examples' params.mk, timed runs of
a command with its output in a log, and the tail of that log."""

import re
import resource
import subprocess
import time


def read_params(path):
    """params.mk's `NAME := value` lines (a value continued over lines
    ending in a backslash joined, as make joins them)."""
    params = {}
    with open(path) as f:
        text = re.sub(r"\\\n\s*", " ", f.read())
        for line in text.splitlines():
            m = re.match(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*:?=\s*(.*?)\s*$", line.split("#", 1)[0])
            if m:
                params[m.group(1)] = m.group(2)
    return params


def timed(cmd, cwd=None, env=None, log=None):
    """Runs cmd; returns (wall seconds, CPU seconds of it and its children, exit code)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    out = open(log, "w") if log else subprocess.DEVNULL
    try:
        rc = subprocess.run(cmd, cwd=cwd, env=env, stdout=out, stderr=subprocess.STDOUT if log else subprocess.DEVNULL).returncode
    finally:
        if log:
            out.close()
    wall = time.perf_counter() - t0
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return wall, cpu, rc


def tail_of(path, lines=3):
    """The file's last lines joined by ' | ' ('' when it cannot be read)."""
    try:
        with open(path) as f:
            return " | ".join(f.read().strip().splitlines()[-lines:])
    except OSError:
        return ""
