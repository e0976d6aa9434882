"""Shared helpers of the Python binding's tests: the CLI to compare with.

ISOCONT_CLI (the built cli/isocont) and ISOCONT_SRCDIR (the source tree)
are set by python/tests/t_python.sh; run by hand from the build tree:
    PYTHONPATH=python ISOCONT_CLI=cli/isocont /usr/bin/python3 -m pytest python/tests
"""
import json
import os
import subprocess

import pytest

SRCDIR = os.environ.get("ISOCONT_SRCDIR",
                        os.path.join(os.path.dirname(__file__), "..", ".."))
CLI = os.environ.get("ISOCONT_CLI", os.path.join("cli", "isocont"))


def src(path):
    """A file of the source tree (examples/...)."""
    return os.path.join(SRCDIR, path)


def cli_json(args, tmp_path, name="out.json"):
    """Runs ``isocont ARGS --json FILE`` and returns (text, dict)."""
    out = os.path.join(str(tmp_path), name)
    p = subprocess.run([CLI] + list(args) + ["--json", out],
                       stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       text=True, timeout=120)
    assert p.returncode in (0, 2), p.stderr
    with open(out) as f:
        text = f.read()
    return text, json.loads(text)


def without_time(d):
    """A JSON summary without its wall-clock fields (time_s)."""
    if isinstance(d, dict):
        return {k: without_time(v) for k, v in d.items() if k != "time_s"}
    if isinstance(d, list):
        return [without_time(v) for v in d]
    return d


def strip_time_text(text):
    """The JSON text without its time_s lines."""
    return "\n".join(l for l in text.splitlines() if '"time_s"' not in l)


@pytest.fixture
def cli():
    if not os.access(CLI, os.X_OK):
        pytest.skip("the isocont CLI (%s) is not built" % CLI)
    return CLI
