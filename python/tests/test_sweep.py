"""A sweep from Python is `tentou sweep`: the same dataset bytes for other thread counts, and
a stopped sweep that resumes to the same table."""
import filecmp

import numpy as np
import pytest

import tentou
from conftest import ROOT

STUDY = """scenario: {scenario}
design: grid
duration: 1.0
variables:
  push:
    magnitude: [600, 1000]
    azimuth: [90, 180, 270]
imu:
  rate: 100
  sites:
    - {{name: waist, link: pelvis, offset: [-0.12, 0, 0]}}
"""


@pytest.fixture
def study(tmp_path):
    path = tmp_path / "study.yaml"
    path.write_text(STUDY.format(scenario=ROOT / "models" / "scenarios" / "paper-push.yaml"))
    return path


def test_sweep_matches_cli(cli, tmp_path, study):
    cli("sweep", study, "-o", tmp_path / "cli", "--threads", 2)
    seen = []
    first = tentou.sweep(study, tmp_path / "py", threads=1,
                         callback=lambda p: seen.append(p) or True)       # stop after a batch
    assert first.status == "stopped" and seen[0]["done"] < seen[0]["total"] == 6
    done = tentou.sweep(study, tmp_path / "py", threads=1, resume=True)
    assert done.status == "complete" and done.progress["done"] == 6
    assert done.progress["resumed"] == seen[0]["done"]
    for name in ("falls.csv", "falls.schema.json", "imu/000003.csv"):
        assert filecmp.cmp(tmp_path / "cli" / name, tmp_path / "py" / name, shallow=False), name
    table = done.table()
    assert len(table["push_magnitude"]) == 6 and np.isfinite(table["push_magnitude"]).all()


def test_sweep_errors_carry_file_line_column(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text(STUDY.format(scenario=ROOT / "models/scenarios/paper-push.yaml")
                   .replace("design: grid", "design: everything"))
    with pytest.raises(tentou.Error) as e:
        tentou.sweep(bad, tmp_path / "out")
    assert e.value.file == str(bad) and e.value.line == 2 and e.value.column > 0
