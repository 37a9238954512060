"""States as numpy views: no copies, read-only where the library computes; stepping by hand
with the scenario's inputs is the episode's fall."""
import numpy as np
import pytest

import tentou
from conftest import SCENARIO


@pytest.fixture(scope="module")
def scenario():
    return tentou.Scenario.load(SCENARIO)


def test_views_share_the_state(scenario):
    s = scenario.start()
    assert s.q.shape == (scenario.model.nq,) and s.v.shape == (scenario.model.nv,)
    assert s.link_pos.shape == (scenario.model.nlink, 3)
    assert s.link_rot.shape == (scenario.model.nlink, 3, 3)
    assert np.shares_memory(s.q, s.array("q"))           # the same memory each time
    q0 = s.q.copy()
    s.v[6:] = 0.5                                        # a write through the view ...
    s.step()
    assert s.time == pytest.approx(scenario.model.timestep)
    assert not np.array_equal(s.q[7:], q0[7:])           # ... is what the step starts from
    with pytest.raises(ValueError):
        s.link_pos[0, 0] = 1.0                           # computed arrays are read-only
    with pytest.raises(ValueError):
        scenario.model.dof_range[0, 0] = 0.0
    q = s.q
    del s
    assert np.isfinite(q).all()                          # a view keeps its state alive


def test_setting_q_updates_link_poses(scenario):
    s = tentou.State(scenario.model)
    q = scenario.model.start_q()
    q[2] = 2.0
    s.q = q
    pelvis = scenario.model.link("pelvis")
    assert s.link_pos[pelvis, 2] == 2.0
    assert np.allclose(s.link_rot[pelvis], np.eye(3))


def test_steps_by_hand_are_the_episode(scenario):
    """tn_step with the scenario's pushes and control, damage recorded: the fall's numbers."""
    fall = scenario.fall()
    steps = int(round(fall.time[-1] / scenario.model.timestep))
    s = scenario.start()
    d = tentou.Damage(scenario.model, scenario.head_link)
    assert s.step(pushes=scenario.pushes, control=scenario.control, n=steps, damage=d) == steps
    assert np.array_equal(s.q, fall.state.q) and s.time == fall.state.time
    assert d.to_dict() == fall.damage.to_dict() and d.yaml() == fall.report_yaml


def test_torques_and_point_forces(scenario):
    s = scenario.start()
    a, b = s.copy(), s.copy()
    tau = np.zeros(scenario.model.nv)
    tau[6 + scenario.model.dof("r_elbow_y")] = 5.0
    a.step(tau=tau, n=20)
    b.step(n=20)
    assert not np.array_equal(a.q, b.q)
    c = s.copy()
    torso = scenario.model.link("torso")
    c.step(forces=[tentou.Force(torso, tuple(s.link_pos[torso]), (50.0, 0, 0))], n=20)
    assert not np.array_equal(c.q, b.q)
    with pytest.raises(ValueError):
        s.step(tau=np.zeros(3))
    with pytest.raises(ValueError):
        s.step(pushes=[tentou.Push(99, (0, 0, 0), (1, 0, 0), 0, 1)])


def test_non_finite_is_an_exception(scenario):
    s = scenario.start()
    s.v[6:] = 1e300
    with pytest.raises(tentou.NonFiniteError):
        s.step(n=5)


def test_control_views_and_keyframe_roundtrip(scenario, tmp_path):
    c = scenario.control
    c.kp[:] = 123.0
    c.target[:] = scenario.model.dof_start
    c.write_keyframe(tmp_path / "k.yaml", "from a test")
    d = scenario.control.load_keyframe(tmp_path / "k.yaml")
    assert np.allclose(d.kp, 123.0)
    assert np.allclose(d.target, scenario.model.dof_start, atol=1e-9)


def test_bodies_ranges_and_preparation():
    from conftest import ADULT, ROOT
    body = tentou.Model.load(ROOT / "models" / "humanoid.yaml")
    elderly = tentou.Model.load(ROOT / "models" / "humanoid.yaml",
                                ROOT / "models" / "ranges" / "elderly-65-85.yaml")
    adult = elderly.with_ranges(ADULT)
    knee = body.dof("r_knee_y")
    assert body.nq == 28 and body.nv == 27 and body.ndof == 21 and body.nlink == 15
    assert not np.array_equal(elderly.dof_range[knee], adult.dof_range[knee])
    assert body.total_mass == pytest.approx(body.link_mass.sum())
    raw = tentou.Scenario.load(SCENARIO, prepare=False)
    ready = tentou.Scenario.load(SCENARIO)
    assert raw.fingerprint != ready.fingerprint
    raw.prepare()
    assert raw.fingerprint == ready.fingerprint
    assert np.array_equal(raw.start().q, ready.start().q)


def test_contacts_are_the_step_list(scenario):
    """The settled stance stands on the feet's bottom corners: the contact list names them, and
    its forces sum to the links' floor forces."""
    s = scenario.start()
    s.step(n=1)
    m = scenario.model
    contacts = s.contacts
    feet = {m.link("r_foot"), m.link("l_foot")}
    links = m.array("geom_link")
    assert len(contacts) == 8
    for c in contacts:
        assert links[c.geom] in feet and m.array("geom_type")[c.geom] == 0  # boxes
        assert c.point in (0, 1, 2, 3)  # the -z half: the soles' corners
        assert c.depth > 0 and c.force[2] > 0
        assert c.pos[2] == pytest.approx(-c.depth, abs=1e-15)
    for link in feet:
        total = sum(c.force for c in contacts if links[c.geom] == link)
        assert total == pytest.approx(s.link_floor_force[link], rel=1e-12)
