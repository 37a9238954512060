"""The FMU of `tentou fmu`, simulated by FMPy (which validates its model description): the
fall of `tentou fall` to 1e-9 (in fact bit for bit), its parameters and inputs those of the
library's own step, saved states that restore exactly, resources that must match."""
import shutil
import zipfile

import numpy as np
import pytest

fmpy = pytest.importorskip("fmpy")
from fmpy.fmi2 import FMU2Slave  # noqa: E402
from fmpy.model_description import read_model_description  # noqa: E402
from fmpy.validation import validate_fmu  # noqa: E402

import tentou  # noqa: E402
from conftest import ADULT, SCENARIO, exact, g9, read_csv  # noqa: E402


@pytest.fixture(scope="module")
def fmu(cli, tmp_path_factory):
    path = tmp_path_factory.mktemp("fmu") / "fall.fmu"
    cli("fmu", SCENARIO, "-o", path)
    return path


@pytest.fixture(scope="module")
def scenario():
    return tentou.Scenario.load(SCENARIO)


def names(md, causality):
    return [v.name for v in md.modelVariables if v.causality == causality]


def test_model_description(fmu, scenario):
    assert validate_fmu(str(fmu)) == []
    md = read_model_description(str(fmu), validate=True)     # against the FMI 2.0 schema
    assert md.fmiVersion == "2.0" and md.coSimulation.modelIdentifier == "fall"
    dofs = scenario.model.dof_names
    assert names(md, "output") == (["root." + c for c in ("x", "y", "z", "qw", "qx", "qy", "qz")]
                                   + ["q." + d for d in dofs] + ["head_height", "damage"])
    assert names(md, "input") == ["tau." + d for d in dofs]
    params = {v.name: v for v in md.modelVariables if v.causality == "parameter"}
    assert float(params["push.fx"].start) == scenario.pushes[0].force[0]
    assert float(params["reflex.kp.r_knee_y"].start) == scenario.control.kp[scenario.model.dof("r_knee_y")]
    with zipfile.ZipFile(fmu) as z:
        assert "binaries/linux64/fall.so" in z.namelist()


def test_fmu_is_the_cli_fall(cli, tmp_path):
    ranges = ADULT                       # a range table given on the command line travels too
    extra = ["--ranges", ranges]
    cli("fall", SCENARIO, "-o", tmp_path, *extra)
    cli("fmu", SCENARIO, "-o", tmp_path / "fall.fmu", *extra)
    cols, rows = read_csv(tmp_path / "trajectory.csv")
    end = float(rows[-1][0])
    r = fmpy.simulate_fmu(str(tmp_path / "fall.fmu"), stop_time=end, output_interval=0.01,
                          validate=True)
    assert len(r) == len(rows)
    q_cli = np.array([exact(row[1:1 + 28]) for row in rows])   # %.17g: the exact doubles
    q_fmu = np.column_stack([r["root." + c[5:]] for c in cols[1:8]] +
                            [r["q." + c] for c in cols[8:1 + 28]])
    assert np.max(np.abs(q_fmu - q_cli)) <= 1e-9
    fall = tentou.fall(SCENARIO, ranges=ranges)
    assert np.max(np.abs(r["head_height"] - fall.head_height)) <= 1e-9
    report = (tmp_path / "report.yaml").read_text()
    assert report.split("\ndamage: ")[1].split()[0] == g9(r["damage"][-1])  # as printed
    assert abs(r["damage"][-1] - fall.report["damage"]) <= 1e-9 * fall.report["damage"]

def run_fmu(fmu, t_end, start=None, tau=None):
    """Steps the FMU by hand to t_end; returns (slave, value references)."""
    md = read_model_description(str(fmu))
    vr = {v.name: v.valueReference for v in md.modelVariables}
    unzipped = fmpy.extract(str(fmu))
    s = FMU2Slave(guid=md.guid, unzipDirectory=unzipped,
                  modelIdentifier=md.coSimulation.modelIdentifier, instanceName="test")
    s.instantiate()
    s.setupExperiment(startTime=0.0)
    s.enterInitializationMode()
    for name, value in (start or {}).items():
        s.setReal([vr[name]], [value])
    s.exitInitializationMode()
    t = 0.0
    while t < t_end - 1e-12:
        if tau:
            s.setReal([vr[n] for n in tau], list(tau.values()))
        s.doStep(currentCommunicationPoint=t, communicationStepSize=0.01)
        t += 0.01
    return s, vr, unzipped


def test_parameters_and_inputs_are_the_library_step(fmu, scenario):
    m = scenario.model
    knee = m.dof("r_knee_y")
    start = {"push.fx": -600.0, "reflex.kp.r_knee_y": 200.0,
             "reflex.target.r_knee_y": float(m.dof_range[knee, 1])}
    tau = {"tau.l_elbow_y": 3.0}
    s, vr, unzipped = run_fmu(fmu, 0.5, start, tau)
    q = s.getReal([vr["root.x"]] + [vr["q." + d] for d in m.dof_names])
    damage = s.getReal([vr["damage"]])[0]
    s.terminate()
    s.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)

    push = scenario.pushes[0]
    push = tentou.Push(push.link, push.point, (-600.0, push.force[1], push.force[2]),
                       push.start, push.duration)
    control = scenario.control
    control.kp[knee] = 200.0
    control.target[knee] = m.dof_range[knee, 1]
    torque = np.zeros(m.nv)
    torque[6 + m.dof("l_elbow_y")] = 3.0
    state = scenario.start()
    d = tentou.Damage(m, scenario.head_link)
    state.step(tau=torque, pushes=[push], control=control, n=500, damage=d)
    assert np.max(np.abs(np.array(q) - np.concatenate([[state.q[0]], state.q[7:]]))) <= 1e-9
    assert abs(damage - d.damage) <= 1e-9 * max(1.0, d.damage)
    assert d.damage != scenario.fall().report["damage"]


def test_saved_states_restore_exactly(fmu):
    s, vr, unzipped = run_fmu(fmu, 0.3)
    saved = s.getFMUstate()
    blob = s.serializeFMUstate(saved)
    watch = [vr["root.z"], vr["damage"], vr["head_height"]]
    for k in range(30):
        s.doStep(currentCommunicationPoint=0.3 + 0.01 * k, communicationStepSize=0.01)
    first = s.getReal(watch)
    s.setFMUstate(saved)
    for k in range(30):
        s.doStep(currentCommunicationPoint=0.3 + 0.01 * k, communicationStepSize=0.01)
    assert s.getReal(watch) == first
    again = s.deserializeFMUState(blob)
    s.setFMUstate(again)
    s.doStep(currentCommunicationPoint=0.3, communicationStepSize=0.3)  # one long step
    assert s.getReal(watch) == first
    s.freeFMUstate(saved)
    s.freeFMUstate(again)
    s.terminate()
    s.freeInstance()
    shutil.rmtree(unzipped, ignore_errors=True)


def test_resources_must_match_the_description(fmu, tmp_path):
    broken = tmp_path / "broken.fmu"
    with zipfile.ZipFile(fmu) as src, zipfile.ZipFile(broken, "w") as dst:
        for item in src.infolist():
            data = src.read(item)
            if item.filename.endswith("paper-push.yaml"):
                data = data.replace(b"force: [-1000, 0, 0]", b"force: [-900, 0, 0]")
            dst.writestr(item, data)
    with pytest.raises(Exception):
        fmpy.simulate_fmu(str(broken), stop_time=0.1)


def test_fmu_command_errors(cli, tmp_path):
    import subprocess
    r = subprocess.run([cli.exe, "fmu", SCENARIO], capture_output=True, text=True)
    assert r.returncode == 2 and "needs the FMU to write" in r.stderr
    r = subprocess.run([cli.exe, "fmu", tmp_path / "nope.yaml", "-o", tmp_path / "x.fmu"],
                       capture_output=True, text=True)
    assert r.returncode == 1 and "nope.yaml: error: cannot open" in r.stderr
    assert not (tmp_path / "x.fmu").exists()


def test_resources_keep_the_relative_body_path(cli, tmp_path):
    """A scenario two folders below its body: resources/ lays them out so the path holds."""
    from conftest import ROOT
    deep = tmp_path / "a" / "b"
    deep.mkdir(parents=True)
    shutil.copy(ROOT / "models" / "humanoid.yaml", tmp_path / "humanoid.yaml")
    text = SCENARIO.read_text().replace("../humanoid.yaml", "../../humanoid.yaml")
    (deep / "push.yaml").write_text(text.replace("../ranges/", str(ROOT / "models/ranges") + "/"))
    cli("fmu", deep / "push.yaml", "-o", tmp_path / "deep.fmu")
    with zipfile.ZipFile(tmp_path / "deep.fmu") as z:
        names = z.namelist()
    assert "resources/scenario/scenario/push.yaml" in names and "resources/humanoid.yaml" in names
    r = fmpy.simulate_fmu(str(tmp_path / "deep.fmu"), stop_time=0.05, output_interval=0.01)
    assert len(r) == 6 and np.isfinite(r["damage"]).all()

    import subprocess
    (deep / "abs.yaml").write_text(text.replace("../../humanoid.yaml", str(tmp_path / "humanoid.yaml"))
                                   .replace("../ranges/", str(ROOT / "models/ranges") + "/"))
    bad = subprocess.run([cli.exe, "fmu", deep / "abs.yaml", "-o", tmp_path / "abs.fmu"],
                         capture_output=True, text=True)
    assert bad.returncode == 1 and "absolute path" in bad.stderr
    assert not (tmp_path / "abs.fmu").exists()
