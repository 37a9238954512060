"""Gymnasium environments for learning protective reflexes (``pip install tentou[gym]``).

A body stands in the scenario's stance and is pushed as the scenario says; each step of the
environment is one control period (10 ms by default) of the library's fixed steps. The agent
sets the PD reflex toward which the body moves -- the per-DOF targets, and optionally the
stiffnesses -- and pays for every newton of damage the fall adds.

- observation: joint angles (ndof, rad), joint rates (ndof, rad/s), root position (3, m),
  root quaternion (4, w x y z), root linear and angular velocity (6, root frame), float64.
- action: in [-1, 1] per DOF, mapped onto the DOF's movable range as its PD target; with
  ``gains=True`` a second ndof block sets each kp on a log scale within the scenario's
  ``kp_range`` (kv stays the scenario's reflex damping).
- reward: minus the damage D the step added (times ``reward_scale``), so an episode's return is
  -D of its fall.
- termination: the body came to rest (the scenario's rest rule, as ``tentou fall`` stops) or
  the simulation became non-finite (``info["nonfinite"]``); truncation: the scenario's duration.

:class:`FallEnv` is one body; :class:`FallVectorEnv` steps ``num_envs`` bodies together in C,
split over POSIX threads with the GIL released (the library's SIMD lanes are not part of its
public API, threads are): results never depend on the thread count. Registered as
``tentou/Fall-v0`` for ``gymnasium.make`` and ``gymnasium.make_vec``."""
from __future__ import annotations

import os
from typing import Any, Dict, List, Optional, Sequence, Tuple, Union

import numpy as np

try:
    import gymnasium
    from gymnasium import spaces
    from gymnasium.vector import AutoresetMode, VectorEnv
    from gymnasium.vector.utils import batch_space
except ImportError as e:  # pragma: no cover - the extra is missing
    raise ImportError("tentou.gym needs Gymnasium: pip install 'tentou[gym]'") from e

from . import _core
from .scenario import PathLike, Scenario

BODY_RUNNING, BODY_REST, BODY_DURATION, BODY_NONFINITE = 0, 1, 2, 3


class _Bodies:
    """The C batch of bodies and the mapping from actions to PD targets and gains."""

    def __init__(self, scenario: Union[PathLike, Scenario], ranges: Optional[PathLike], n: int,
                 threads: int, control_period: float, gains: bool) -> None:
        if not isinstance(scenario, Scenario):
            scenario = Scenario.load(scenario, ranges)
        self.scenario = scenario
        m = scenario.model
        self.ndof = m.ndof
        self.gains = gains
        self.nsub = max(1, int(round(control_period / m.timestep)))
        self.batch = _core.Batch(scenario._core, n, threads)
        self.target = np.asarray(self.batch.array("target"))
        self.kp = np.asarray(self.batch.array("kp"))
        self.damage = np.asarray(self.batch.array("damage"))
        self.time = np.asarray(self.batch.array("time"))
        self.status = np.asarray(self.batch.array("status"))
        rng = m.dof_range
        self.lo, self.span = rng[:, 0].copy(), (rng[:, 1] - rng[:, 0]).copy()
        klo, khi = scenario.reflex_kp_range
        self.log_kp, self.log_kp_span = np.log(klo), np.log(khi) - np.log(klo)
        self.obs = np.zeros((n, 2 * m.ndof + 13))
        act = spaces.Box(-1.0, 1.0, (m.ndof * (2 if gains else 1),), np.float32)
        obs = spaces.Box(-np.inf, np.inf, (2 * m.ndof + 13,), np.float64)
        self.action_space, self.observation_space = act, obs

    def apply(self, i: Union[int, slice], action: np.ndarray) -> None:
        a = np.clip(np.asarray(action, dtype=np.float64), -1.0, 1.0)
        self.target[i] = self.lo + 0.5 * (a[..., :self.ndof] + 1.0) * self.span
        if self.gains:
            self.kp[i] = np.exp(self.log_kp + 0.5 * (a[..., self.ndof:] + 1.0) * self.log_kp_span)

    def observe(self) -> np.ndarray:
        self.batch.observe(self.obs)
        return self.obs.copy()


class FallEnv(gymnasium.Env):
    """One body of a scenario: learn the reflex that makes its fall hurt least."""

    metadata: Dict[str, Any] = {"render_modes": []}

    def __init__(self, scenario: Union[PathLike, Scenario], ranges: Optional[PathLike] = None,
                 control_period: float = 0.01, gains: bool = False, push_jitter: float = 0.0,
                 reward_scale: float = 1.0, render_mode: Optional[str] = None) -> None:
        """``scenario``: a path or a loaded Scenario (``ranges`` replaces a path's range table);
        ``control_period``: seconds of simulation per step; ``gains``: the action also sets kp;
        ``push_jitter``: each reset scales the pushes by a factor drawn uniformly in
        [1 - jitter, 1 + jitter]; ``reward_scale``: the reward is -scale * added damage."""
        if render_mode is not None:
            raise ValueError("tentou.gym.FallEnv renders nothing (use tentou-view on a trajectory)")
        self._b = _Bodies(scenario, ranges, 1, 1, control_period, gains)
        self.scenario = self._b.scenario
        self.action_space = self._b.action_space
        self.observation_space = self._b.observation_space
        self.push_jitter = float(push_jitter)
        self.reward_scale = float(reward_scale)
        self.render_mode = None

    def reset(self, *, seed: Optional[int] = None,
              options: Optional[Dict[str, Any]] = None) -> Tuple[np.ndarray, Dict[str, Any]]:
        super().reset(seed=seed)
        scale = 1.0 + self.push_jitter * self.np_random.uniform(-1.0, 1.0)
        self._b.batch.reset(0, scale)
        return self._b.observe()[0], {"damage": 0.0, "time": float(self._b.time[0]),
                                      "push_scale": scale}

    def step(self, action: np.ndarray) -> Tuple[np.ndarray, float, bool, bool, Dict[str, Any]]:
        b = self._b
        if b.status[0] != BODY_RUNNING:
            raise RuntimeError("the episode has ended: call reset()")
        before = float(b.damage[0])
        b.apply(0, action)
        b.batch.step(b.nsub)
        status = int(b.status[0])
        reward = -self.reward_scale * (float(b.damage[0]) - before)
        info = {"damage": float(b.damage[0]), "time": float(b.time[0]),
                "nonfinite": status == BODY_NONFINITE}
        return (b.observe()[0], reward, status in (BODY_REST, BODY_NONFINITE),
                status == BODY_DURATION, info)

    def report(self) -> str:
        """The damage report of the episode so far (the YAML of tentou fall's report)."""
        return self._b.batch.report(0)


class FallVectorEnv(VectorEnv):
    """``num_envs`` bodies of one scenario stepped together in C threads; sub-environments
    that end are reset at the next step (Gymnasium's next-step autoreset)."""

    metadata: Dict[str, Any] = {"render_modes": [], "autoreset_mode": AutoresetMode.NEXT_STEP}

    def __init__(self, scenario: Union[PathLike, Scenario], num_envs: int = 4,
                 threads: Optional[int] = None, ranges: Optional[PathLike] = None,
                 control_period: float = 0.01, gains: bool = False, push_jitter: float = 0.0,
                 reward_scale: float = 1.0, render_mode: Optional[str] = None) -> None:
        """As :class:`FallEnv`, with ``threads`` (default: the cores, at most num_envs)."""
        if render_mode is not None:
            raise ValueError("tentou.gym.FallVectorEnv renders nothing")
        threads = threads or min(num_envs, os.cpu_count() or 1)
        self._b = _Bodies(scenario, ranges, num_envs, threads, control_period, gains)
        self.scenario = self._b.scenario
        self.num_envs = num_envs
        self.single_action_space = self._b.action_space
        self.single_observation_space = self._b.observation_space
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.push_jitter = float(push_jitter)
        self.reward_scale = float(reward_scale)
        self.render_mode = None
        self._rngs: List[np.random.Generator] = [np.random.default_rng() for _ in range(num_envs)]
        self._ended = np.zeros(num_envs, dtype=bool)

    def _reset_one(self, i: int) -> None:
        scale = 1.0 + self.push_jitter * self._rngs[i].uniform(-1.0, 1.0)
        self._b.batch.reset(i, scale)

    def reset(self, *, seed: Union[int, Sequence[int], None] = None,
              options: Optional[Dict[str, Any]] = None) -> Tuple[np.ndarray, Dict[str, Any]]:
        if seed is not None:
            seeds = [seed + i for i in range(self.num_envs)] if isinstance(seed, int) else seed
            if len(seeds) != self.num_envs:
                raise ValueError(f"needs {self.num_envs} seeds")
            self._rngs = [np.random.default_rng(s) for s in seeds]
        for i in range(self.num_envs):
            self._reset_one(i)
        self._ended[:] = False
        return self._b.observe(), {"damage": self._b.damage.copy(), "time": self._b.time.copy()}

    def step(self, actions: np.ndarray):
        b = self._b
        restarting = self._ended.copy()
        for i in np.flatnonzero(restarting):        # next-step autoreset: these only restart
            self._reset_one(int(i))
        before = b.damage.copy()
        running = ~restarting
        b.apply(slice(None), actions)
        b.batch.step(b.nsub, restarting.view(np.uint8))
        status = b.status.copy()
        rewards = np.where(running, -self.reward_scale * (b.damage - before), 0.0)
        terminated = running & ((status == BODY_REST) | (status == BODY_NONFINITE))
        truncated = running & (status == BODY_DURATION)
        self._ended = terminated | truncated
        infos = {"damage": b.damage.copy(), "time": b.time.copy(),
                 "nonfinite": status == BODY_NONFINITE}
        return b.observe(), rewards, terminated, truncated, infos


if "tentou/Fall-v0" not in gymnasium.registry:
    gymnasium.register(id="tentou/Fall-v0", entry_point="tentou.gym:FallEnv",
                       vector_entry_point="tentou.gym:FallVectorEnv")
