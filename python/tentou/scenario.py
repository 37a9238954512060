"""Scenarios and whole falls: the experiment of ``tentou fall``, its report and trajectory."""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np

from . import _core
from .model import Control, Damage, Model, Push, State

PathLike = Union[str, "os.PathLike[str]"]

END_NAMES = {0: "duration", 1: "rest", 2: "stopped"}


class Scenario:
    """A loaded scenario: body, range table, floor, step, pushes, reaction, damage weights and
    stopping rule (docs/scenario-format.md); once prepared, its stance balanced and settled."""

    def __init__(self, core: _core.Scenario) -> None:
        self._core = core
        self.model = Model(core.model)
        """the scenario's model (body + ranges + options)"""

    @classmethod
    def load(cls, path: PathLike, ranges: Optional[PathLike] = None,
             prepare: bool = True) -> "Scenario":
        """Loads the scenario at ``path``; ``ranges`` replaces its range table. Unless
        ``prepare`` is False the stance is then prepared (:meth:`prepare`), as the commands do.

        Raises a :class:`tentou.Error` subclass whose str() is 'file:line:col: error: ...'."""
        return cls(_core.Scenario.load(os.fspath(path),
                                       None if ranges is None else os.fspath(ranges), prepare))

    def prepare(self) -> None:
        """Balances the stance over the feet, checks that the step can integrate every gain and
        the floor, and settles the stance at rest on the floor (tn_scenario_prepare). Do it
        before reading the scenario's control or starting a state; again gives the same start."""
        self._core.prepare()

    @property
    def path(self) -> str:
        return self._core.path

    @property
    def body_path(self) -> str:
        return self._core.body_path

    @property
    def ranges_path(self) -> Optional[str]:
        return self._core.ranges_path

    @property
    def duration(self) -> float:
        return self._core.duration

    @property
    def record_rate(self) -> float:
        return self._core.record_rate

    @property
    def rest(self) -> Tuple[float, float]:
        """(speed m/s, time s) of the early stop at rest; time 0 never stops early."""
        return self._core.rest_speed, self._core.rest_time

    @property
    def head_link(self) -> int:
        return self._core.head_link

    @property
    def reflex_kp_range(self) -> Tuple[float, float]:
        return self._core.reflex_kp_range

    @property
    def fingerprint(self) -> int:
        """A hash of everything that defines the fall (the evolution's checkpoint key)."""
        return self._core.fingerprint

    @property
    def pushes(self) -> List[Push]:
        return [Push(link, point, force, start, duration)
                for link, point, force, start, duration in self._core.pushes]

    @property
    def control(self) -> Control:
        """A copy of the scenario's control (standing and reflex gains, targets = the stance)."""
        return Control._wrap(self._core.control, self.model)

    def keyframe(self, path: PathLike) -> Control:
        """The scenario's control with a keyframe file's kp and targets."""
        return self.control.load_keyframe(os.fspath(path))

    def start(self, state: Optional[State] = None) -> State:
        """Puts ``state`` (a new one when None) at the settled start, at rest, time 0."""
        if state is None:
            state = State(self.model)
        self._core.start(state._core)
        return state

    def fall(self, control: Optional[Control] = None,
             keyframe: Optional[PathLike] = None) -> "Fall":
        """Runs the scenario's episode as ``tentou fall`` does (same steps, same frames, same
        report), under ``control`` or the scenario's own with ``keyframe`` applied."""
        if control is not None and keyframe is not None:
            raise ValueError("give control or keyframe, not both")
        if keyframe is not None:
            control = self.keyframe(keyframe)
        end, state, damage, n, t, q, pos = _core.fall(
            self._core, None if control is None else control._core)
        m = self.model
        d = Damage(m, _core_obj=damage)
        ranges = self.ranges_path
        report = {"scenario": self.path, "body": os.path.normpath(self.body_path),
                  "ranges": None if ranges is None else os.path.normpath(ranges),
                  "keyframe": None if keyframe is None else os.fspath(keyframe),
                  "end": END_NAMES[end]}
        report.update(d.to_dict())
        return Fall(end=END_NAMES[end], report=report, report_yaml=d.yaml(),
                    time=np.frombuffer(t, dtype=np.float64),
                    q=np.frombuffer(q, dtype=np.float64).reshape(n, m.nq),
                    link_pos=np.frombuffer(pos, dtype=np.float64).reshape(n, m.nlink, 3),
                    state=State(m, state), damage=d, model=m, head_link=self.head_link)


@dataclass
class Fall:
    """One fall: why it ended, its report and its trajectory (the recorded frames of
    trajectory.csv: the first state, every 1/record_rate s, and the last)."""

    end: str
    """'rest', 'duration' or 'stopped'"""
    report: Dict[str, Any]
    """the report as a dict: the keys and exact values of report.yaml"""
    report_yaml: str
    """the damage part of report.yaml, byte for byte as the library writes it"""
    time: np.ndarray
    """(nframe,) s"""
    q: np.ndarray
    """(nframe, nq) positions"""
    link_pos: np.ndarray
    """(nframe, nlink, 3) link origins in world (m)"""
    state: State = field(repr=False)
    """the state the fall ended in"""
    damage: Damage = field(repr=False)
    model: Model = field(repr=False)
    head_link: int = -1

    @property
    def head_height(self) -> np.ndarray:
        """Height of the head link's origin (the neck joint) at every frame (m)."""
        if self.head_link < 0:
            raise ValueError("the scenario names no head link")
        return self.link_pos[:, self.head_link, 2]

    def joint_angles(self) -> np.ndarray:
        """(nframe, ndof) DOF angles (rad)."""
        return self.q[:, self.model.nq - self.model.ndof:]


def fall(scenario: Union[PathLike, Scenario], ranges: Optional[PathLike] = None,
         keyframe: Optional[PathLike] = None, control: Optional[Control] = None) -> Fall:
    """One fall of a scenario (a path or a loaded :class:`Scenario`): ``tentou fall`` in Python."""
    if not isinstance(scenario, Scenario):
        scenario = Scenario.load(scenario, ranges)
    elif ranges is not None:
        raise ValueError("ranges applies to a scenario path, not to a loaded Scenario")
    return scenario.fall(control=control, keyframe=keyframe)
