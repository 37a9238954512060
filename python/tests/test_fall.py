"""A fall from Python is the fall of `tentou fall`, bit for bit: report and trajectory."""
import pytest

import numpy as np

import tentou
from conftest import ADULT, ROOT, SCENARIO, exact, g9, read_csv, report_body


@pytest.mark.parametrize("ranges", [None, ADULT], ids=["elderly", "adult"])
def test_fall_matches_cli(cli, tmp_path, ranges):
    args = [SCENARIO, "-o", tmp_path] + (["--ranges", ranges] if ranges else [])
    cli("fall", *args)
    fall = tentou.fall(SCENARIO, ranges=ranges)

    header, body = report_body(tmp_path / "report.yaml")
    assert fall.report_yaml == body                      # the damage report, byte for byte
    assert header["end"] == fall.end == fall.report["end"]
    r = fall.report
    assert g9(r["damage"]) == body.split()[1]
    assert r["body"] == header["body"] and r["ranges"] == header["ranges"]
    for name, link in r["links"].items():                # every number of the dict, as printed
        block = body.split(f"\n  {name}:\n", 1)[1]
        assert f"peak_force: {g9(link['peak_force'])} " in block
        assert f"impulse: {g9(link['impulse'])} " in block
        first = "null" if link["first_impact"] is None else g9(link["first_impact"])
        assert f"first_impact: {first} " in block
        peak = "null" if link["peak_time"] is None else g9(link["peak_time"])
        assert f"peak_time: {peak} " in block
    assert f"hic15: {g9(r['head']['hic15'])}\n" in body

    cols, rows = read_csv(tmp_path / "trajectory.csv")
    m = fall.model
    assert len(rows) == len(fall.time)
    nq = m.nq
    q = np.array([exact(row[1:1 + nq]) for row in rows])
    assert np.array_equal(q, fall.q)                     # %.17g: the exact doubles
    assert [row[0] for row in rows] == [g9(t) for t in fall.time]
    pos = [row[1 + nq:] for row in rows]
    assert pos == [[g9(x) for x in frame.ravel()] for frame in fall.link_pos]
    head = cols.index("head_z")
    assert [row[head] for row in rows] == [g9(z) for z in fall.head_height]


def test_keyframe_fall_matches_cli(cli, tmp_path):
    key = tmp_path / "k.yaml"
    key.write_text("keyframe:\n  r_hip_y: {kp: 300, target: 60}\n  l_hip_y: {kp: 300, target: 60}\n")
    cli("fall", SCENARIO, "--keyframe", key, "-o", tmp_path / "out")
    fall = tentou.fall(SCENARIO, keyframe=key)
    assert fall.report_yaml == report_body(tmp_path / "out" / "report.yaml")[1]
    plain = tentou.fall(SCENARIO)
    assert fall.report["damage"] != plain.report["damage"]
    hip = fall.model.dof("r_hip_y")
    assert tentou.Scenario.load(SCENARIO).keyframe(key).target[hip] == pytest.approx(np.radians(60))


def test_errors_carry_file_line_column(tmp_path):
    bad = tmp_path / "bad.yaml"
    models = ROOT / "models"
    bad.write_text(SCENARIO.read_text().replace("duration: 3.0", "duration: -3.0")
                   .replace("../humanoid.yaml", str(models / "humanoid.yaml"))
                   .replace("../ranges/", str(models / "ranges") + "/"))
    with pytest.raises(tentou.SchemaError) as e:
        tentou.Scenario.load(bad)
    assert e.value.file == str(bad) and e.value.line == 6 and e.value.column > 1
    assert str(e.value).startswith(f"{bad}:6:{e.value.column}: error: ")
    assert isinstance(e.value, tentou.Error) and e.value.code

    with pytest.raises(tentou.ParseError) as e:
        tentou.Model.load(ROOT / "test/data/bad-not-yaml.yaml")
    assert e.value.line > 0 and e.value.column > 0
    with pytest.raises(tentou.FileError):
        tentou.Scenario.load(tmp_path / "missing.yaml")
    short = tmp_path / "short.yaml"
    short.write_text("dofs:\n  r_knee_y: {min: -10, max: 0, start: -5}\n")
    with pytest.raises(tentou.Error) as e:
        tentou.Scenario.load(SCENARIO, ranges=short)
    assert e.value.file == str(short)
