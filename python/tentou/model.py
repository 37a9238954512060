"""Models, states, controls and damage records: the library's objects with numpy arrays.

Arrays are views of the library's own memory, never copies: ``State.q`` and ``State.v`` are
writable (write them and the next step starts there), everything the library computes
(link poses, forces, accelerations, model tables, damage per link) is read-only. A view keeps
its object alive, so an array stays valid as long as it is referenced."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Dict, Iterable, List, Optional, Sequence, Tuple, Union

import numpy as np

from . import _core

ArrayLike = Union[np.ndarray, Sequence[float]]
Vec3 = Tuple[float, float, float]


def _view(obj: Any, name: str) -> np.ndarray:
    return np.asarray(obj.array(name))


@dataclass(frozen=True)
class Push:
    """A world force at a point fixed on a link, acting on every step whose start time lies in
    [start, start + duration)."""

    link: int
    """index of the link pushed"""
    point: Vec3
    """point of application in the link frame (m)"""
    force: Vec3
    """world force (N)"""
    start: float
    """s"""
    duration: float
    """s"""

    def _tuple(self) -> tuple:
        return (int(self.link), tuple(map(float, self.point)), tuple(map(float, self.force)),
                float(self.start), float(self.duration))


@dataclass(frozen=True)
class Force:
    """A world force at a world point on a link, for one step."""

    link: int
    point: Vec3
    force: Vec3

    def _tuple(self) -> tuple:
        return (int(self.link), tuple(map(float, self.point)), tuple(map(float, self.force)))


@dataclass(frozen=True)
class Contact:
    """One geometry point pressed into the floor in the last step (tn_contact)."""

    geom: int
    """the model's contact geometry (a row of ``Model.array("geom_type")`` and the rest)"""
    point: int
    """its point: a box's corner k (bit a: the + half edge along axis a), 0 for a sphere, a
    capsule's end 0 (-z) or 1 (+z)"""
    pos: np.ndarray
    """where it is, world (m)"""
    depth: float
    """how far below the floor (m)"""
    force: np.ndarray
    """the floor's force on it, world (N)"""


class Model:
    """An immutable body: links, joints and DOFs (tn_model). Load one with :meth:`load`, or take
    a scenario's with ``Scenario.model``."""

    def __init__(self, core: _core.Model) -> None:
        self._core = core

    @classmethod
    def load(cls, body: str, ranges: Optional[str] = None) -> "Model":
        """Loads a body file, applying the range table ``ranges`` when given.

        Raises a :class:`tentou.Error` subclass carrying file, line and column."""
        return cls(_core.Model.load(str(body), None if ranges is None else str(ranges)))

    def with_ranges(self, ranges: str) -> "Model":
        """A copy of the model with the range table at ``ranges`` applied."""
        return Model(self._core.with_ranges(str(ranges)))

    # sizes and names
    @property
    def name(self) -> str:
        return self._core.name

    @property
    def floating(self) -> bool:
        """True when the root is free (position + unit quaternion)."""
        return self._core.floating

    @property
    def nlink(self) -> int:
        return self._core.nlink

    @property
    def ndof(self) -> int:
        return self._core.ndof

    @property
    def nq(self) -> int:
        return self._core.nq

    @property
    def nv(self) -> int:
        return self._core.nv

    @property
    def total_mass(self) -> float:
        return self._core.total_mass

    @property
    def stature(self) -> float:
        return self._core.stature

    @property
    def timestep(self) -> float:
        return self._core.timestep

    @property
    def integrator(self) -> str:
        return self._core.integrator

    @property
    def link_names(self) -> Tuple[str, ...]:
        return self._core.link_names

    @property
    def joint_names(self) -> Tuple[str, ...]:
        return self._core.joint_names

    @property
    def dof_names(self) -> Tuple[str, ...]:
        return self._core.dof_names

    @property
    def dof_motions(self) -> Tuple[str, ...]:
        """The anatomical meaning of +q of each DOF ("flexion", "abduction", ...)."""
        return self._core.dof_motions

    def link(self, name: str) -> int:
        """The index of the link called ``name`` (KeyError when absent)."""
        try:
            return self.link_names.index(name)
        except ValueError:
            raise KeyError(f"no link named '{name}'") from None

    def dof(self, name: str) -> int:
        """The index of the DOF called ``name`` (KeyError when absent)."""
        try:
            return self.dof_names.index(name)
        except ValueError:
            raise KeyError(f"no DOF named '{name}'") from None

    # tables (read-only views)
    def array(self, name: str) -> np.ndarray:
        """A read-only view of a model table by its C name; see :meth:`arrays`."""
        return _view(self._core, name)

    def arrays(self) -> Tuple[str, ...]:
        """Names :meth:`array` accepts (link_mass, dof_range, ...)."""
        return self._core.arrays()

    @property
    def dof_range(self) -> np.ndarray:
        """Movable range [min, max] of every DOF (rad), (ndof, 2)."""
        return self.array("dof_range")

    @property
    def dof_start(self) -> np.ndarray:
        """Start angle of every DOF (rad), (ndof,)."""
        return self.array("dof_start")

    @property
    def link_mass(self) -> np.ndarray:
        """Mass of every link (kg), (nlink,)."""
        return self.array("link_mass")

    @property
    def link_parent(self) -> np.ndarray:
        """Parent of every link, -1 for the root, (nlink,)."""
        return self.array("link_parent")

    @property
    def link_damage_weight(self) -> np.ndarray:
        """w_i of the damage sum, (nlink,)."""
        return self.array("link_damage_weight")

    def start_q(self) -> np.ndarray:
        """The start pose: root at rest at the origin, DOFs at their start angles, (nq,)."""
        return np.frombuffer(self._core.start_q(), dtype=np.float64).copy()

    def __repr__(self) -> str:
        return f"<tentou.Model {self.name!r}: {self.nlink} links, {self.ndof} DOFs>"


class Control:
    """PD control toward one keyframe (tn_control): tau = kp (target - q) + kv (target_vel - qd)
    per DOF after ``onset``; before it the standing gains hold the start pose. The per-DOF
    arrays are writable views."""

    def __init__(self, model: Model, kp: float = 0.0, kv: float = 0.0,
                 _core_obj: Optional[_core.Control] = None) -> None:
        """A control that holds the start pose with gains kp, kv and reacts toward it."""
        self._core = _core_obj if _core_obj is not None else _core.Control(model._core, kp, kv)
        self.model = model

    @classmethod
    def _wrap(cls, core: _core.Control, model: Model) -> "Control":
        return cls(model, _core_obj=core)

    @property
    def onset(self) -> float:
        """Reaction time (s)."""
        return self._core.onset

    @onset.setter
    def onset(self, value: float) -> None:
        self._core.onset = float(value)

    @property
    def kp(self) -> np.ndarray:
        """Reflex stiffness per DOF (N m/rad)."""
        return _view(self._core, "kp")

    @property
    def kv(self) -> np.ndarray:
        """Reflex damping per DOF (N m s/rad)."""
        return _view(self._core, "kv")

    @property
    def target(self) -> np.ndarray:
        """Keyframe angle per DOF (rad)."""
        return _view(self._core, "target")

    @property
    def target_vel(self) -> np.ndarray:
        """Keyframe rate per DOF (rad/s)."""
        return _view(self._core, "target_vel")

    @property
    def stand_kp(self) -> np.ndarray:
        """Holding stiffness before the onset (N m/rad)."""
        return _view(self._core, "stand_kp")

    @property
    def stand_kv(self) -> np.ndarray:
        """Holding damping before the onset (N m s/rad)."""
        return _view(self._core, "stand_kv")

    def copy(self) -> "Control":
        return Control._wrap(self._core.copy(), self.model)

    def load_keyframe(self, path: str) -> "Control":
        """Reads kp and target of the DOFs a keyframe file names (all or nothing); returns self."""
        self._core.load_keyframe(str(path))
        return self

    def write_keyframe(self, path: str, comment: Optional[str] = None) -> None:
        """Writes kp and targets as a keyframe file, atomically."""
        self._core.write_keyframe(str(path), comment)

    def torques(self, state: "State", t: float) -> np.ndarray:
        """The PD torques (nv) at time t for the state's q and v."""
        return np.frombuffer(self._core.torques(state._core, float(t)), dtype=np.float64)


class Damage:
    """The damage and injury measures of an episode: D = sum of w_i * peak vertical floor force,
    per-link impulses, first impacts and speeds, the head's HIC15."""

    def __init__(self, model: Model, head_link: int = -1,
                 _core_obj: Optional[_core.Damage] = None) -> None:
        self._core = _core_obj if _core_obj is not None else _core.Damage(model._core, head_link)
        self.model = model

    def record(self, state: "State") -> None:
        """Records one completed step (after each step)."""
        self._core.record(state._core)

    @property
    def damage(self) -> float:
        """D (N, weighted)."""
        return self._core.damage

    @property
    def hic15(self) -> float:
        return self._core.hic15

    @property
    def time(self) -> float:
        return self._core.time

    def array(self, name: str) -> np.ndarray:
        """A read-only per-link array: link_peak_force, link_peak_time, link_impulse,
        link_first_impact, link_impact_speed, link_touching."""
        return _view(self._core, name)

    def yaml(self) -> str:
        """The report exactly as the library writes it (the body of tentou fall's report.yaml)."""
        return self._core.yaml()

    def to_dict(self) -> Dict[str, Any]:
        """The report as a dict with the keys of report.yaml and the exact doubles."""
        c, m = self._core, self.model
        stiffness, damping = c.floor
        out: Dict[str, Any] = {
            "damage": c.damage, "floor": {"stiffness": stiffness, "damping": damping},
            "timestep": m.timestep, "integrator": m.integrator, "time": c.time,
        }
        if c.head_link >= 0:
            t1, t2 = c.hic15_window
            out["head"] = {"link": m.link_names[c.head_link], "hic15": c.hic15,
                           "hic15_window": [t1, t2], "peak_acceleration": c.head_peak_acceleration}
        weight = m.link_damage_weight
        peak, peak_time = self.array("link_peak_force"), self.array("link_peak_time")
        impulse, first = self.array("link_impulse"), self.array("link_first_impact")
        speed = self.array("link_impact_speed")
        out["links"] = {
            name: {"weight": float(weight[i]), "peak_force": float(peak[i]),
                   "peak_time": None if first[i] < 0 else float(peak_time[i]),
                   "impulse": float(impulse[i]),
                   "first_impact": None if first[i] < 0 else float(first[i]),
                   "impact_speed": float(speed[i])}
            for i, name in enumerate(m.link_names)}
        return out


def _pushes(pushes: Optional[Iterable[Push]]) -> Optional[List[tuple]]:
    return None if pushes is None else [p._tuple() for p in pushes]


class State:
    """What a step changes (tn_state): time, q, v, forces, contact, link poses.

    ``q`` = [pelvis position, pelvis quaternion (w x y z), joint angles]; ``v`` = [pelvis linear
    and angular velocity in the pelvis frame, joint rates]. Both are writable views: after
    writing them, call :meth:`kinematics` before reading link poses (a step needs nothing)."""

    def __init__(self, model: Model, _core_obj: Optional[_core.State] = None) -> None:
        """A state of ``model`` at its start pose, at rest, time 0."""
        self._core = _core_obj if _core_obj is not None else _core.State(model._core)
        self.model = model
        self._q = _view(self._core, "q")
        self._v = _view(self._core, "v")

    @property
    def time(self) -> float:
        """Simulated time (s)."""
        return self._core.time

    @time.setter
    def time(self, value: float) -> None:
        self._core.time = float(value)

    @property
    def q(self) -> np.ndarray:
        """Positions (nq), a writable view."""
        return self._q

    @q.setter
    def q(self, value: ArrayLike) -> None:
        self._q[:] = value
        self._core.kinematics()

    @property
    def v(self) -> np.ndarray:
        """Velocities (nv), a writable view."""
        return self._v

    @v.setter
    def v(self, value: ArrayLike) -> None:
        self._v[:] = value
        self._core.kinematics()

    @property
    def link_pos(self) -> np.ndarray:
        """Link origins (joint centres) in world (m), (nlink, 3), read-only."""
        return _view(self._core, "link_pos")

    @property
    def link_rot(self) -> np.ndarray:
        """Link-to-world rotations, (nlink, 3, 3), read-only."""
        return _view(self._core, "link_rot")

    @property
    def link_vel(self) -> np.ndarray:
        """World linear velocity of each link origin and angular velocity, (nlink, 6)."""
        return _view(self._core, "link_vel")

    @property
    def link_floor_force(self) -> np.ndarray:
        """Total floor force on each link after the last step (N), (nlink, 3)."""
        return _view(self._core, "link_floor_force")

    @property
    def contacts(self) -> List[Contact]:
        """The last step's contacts, one per geometry point pressed into the floor (as
        MuJoCo's contact array): which geometry (the model's ``geom_*`` rows) and point, where
        (world, m), how deep (m) and the floor's force on it (world, N)."""
        return [Contact(g, k, np.array(p), d, np.array(f))
                for g, k, p, d, f in self._core.contacts()]

    @property
    def qacc(self) -> np.ndarray:
        """Accelerations of the last dynamics evaluation (nv)."""
        return _view(self._core, "qacc")

    @property
    def qfrc_control(self) -> np.ndarray:
        """PD torques of the last evaluation (nv)."""
        return _view(self._core, "qfrc_control")

    @property
    def qfrc_passive(self) -> np.ndarray:
        """Joint friction and limit torques of the last evaluation (nv)."""
        return _view(self._core, "qfrc_passive")

    def array(self, name: str) -> np.ndarray:
        """Any state array by its C name (q, v, qacc, qfrc, qfrc_passive, qfrc_control, xfrc,
        link_pos, link_rot, link_vel, link_floor_force)."""
        return _view(self._core, name)

    def reset(self) -> None:
        """Start pose, at rest, time 0."""
        self._core.reset()

    def kinematics(self) -> None:
        """Recomputes link poses and velocities from q and v."""
        self._core.kinematics()

    def copy(self) -> "State":
        """An independent copy."""
        return State(self.model, self._core.copy())

    def com(self) -> np.ndarray:
        """Whole-body centre of mass in world (m)."""
        return np.array(self._core.com())

    def energy(self) -> Tuple[float, float]:
        """(kinetic, potential) energy (J)."""
        return self._core.energy()

    def step(self, tau: Optional[ArrayLike] = None, pushes: Optional[Iterable[Push]] = None,
             control: Optional[Control] = None, forces: Optional[Iterable[Force]] = None,
             n: int = 1, damage: Optional[Damage] = None) -> int:
        """Advances the state by ``n`` fixed steps with the same inputs: generalized forces
        ``tau`` (nv, held over each step), time-windowed ``pushes``, PD ``control`` (e.g. a
        keyframe's, see :meth:`Control.load_keyframe`), point ``forces``; records each step into
        ``damage`` when given. Returns the steps taken; raises NonFiniteError (the state kept
        at the last finite step) if the simulation blew up."""
        if tau is not None:
            tau = np.ascontiguousarray(tau, dtype=np.float64)
        return self._core.steps(
            int(n), tau, _pushes(pushes),
            None if forces is None else [f._tuple() for f in forces],
            None if control is None else control._core,
            None if damage is None else damage._core)
