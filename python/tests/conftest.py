"""Shared fixtures: the repository, the tentou command the package is checked against, and
small readers of its outputs that keep every number's exact text."""
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[2]
SCENARIO = ROOT / "models" / "scenarios" / "paper-push.yaml"
ADULT = ROOT / "models" / "ranges" / "adult-30-50.yaml"


@pytest.fixture(scope="session")
def cli():
    """Runs build/bin/tentou (or $TENTOU_CLI) with the given arguments; returns its stdout."""
    exe = os.environ.get("TENTOU_CLI", str(ROOT / "build" / "bin" / "tentou"))
    assert os.access(exe, os.X_OK), f"{exe} is not built (make)"

    def run(*args):
        r = subprocess.run([exe, *map(str, args)], capture_output=True, text=True, cwd=ROOT)
        assert r.returncode == 0, f"tentou {' '.join(map(str, args))}: {r.stderr}"
        return r.stdout
    run.exe = exe
    return run


def read_csv(path):
    """(header, rows of text fields) of a CSV whose comment lines start with '#'."""
    lines = [l for l in Path(path).read_text().splitlines() if not l.startswith("#")]
    return lines[0].split(","), [l.split(",") for l in lines[1:]]


def report_body(path):
    """report.yaml of tentou fall: (header dict of its first lines, the damage report text)."""
    text = Path(path).read_text()
    head, body = text.split("damage: ", 1)
    fields = dict(l.split(": ", 1) for l in head.splitlines()[1:])
    return fields, "damage: " + body


def g9(x):
    """A double as the library prints %.9g."""
    return "%.9g" % x


def exact(fields):
    """Text fields printed with %.17g, as doubles (exact)."""
    return np.array([float(f) for f in fields])


def pytest_sessionstart(session):
    """test/python.sh installs the package into $TENTOU_SITE: make sure that one is tested."""
    import tentou
    site = os.environ.get("TENTOU_SITE")
    if site:
        assert Path(tentou.__file__).resolve().is_relative_to(Path(site).resolve()), tentou.__file__
