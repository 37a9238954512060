"""The Gymnasium environments: Gymnasium's own checker, random-policy rollouts, and a body
whose reflex is the scenario's own falling exactly as `tentou fall` does."""
import numpy as np
import pytest

gymnasium = pytest.importorskip("gymnasium")
from gymnasium.utils.env_checker import check_env  # noqa: E402

import tentou  # noqa: E402
from tentou import _core  # noqa: E402
from tentou.gym import FallEnv, FallVectorEnv  # noqa: E402
from conftest import SCENARIO, report_body  # noqa: E402


@pytest.fixture(scope="module")
def scenario():
    return tentou.Scenario.load(SCENARIO)


@pytest.mark.parametrize("gains", [False, True], ids=["targets", "targets+gains"])
def test_check_env(scenario, gains):
    env = FallEnv(scenario, gains=gains, push_jitter=0.2)
    check_env(env)
    assert env.action_space.shape == (scenario.model.ndof * (2 if gains else 1),)
    assert env.observation_space.shape == (2 * scenario.model.ndof + 13,)


@pytest.mark.parametrize("policy", ["held", "every-step"])
def test_random_rollout(scenario, policy):
    """A random reflex held from the push on comes to rest; one redrawn every step may not."""
    env = gymnasium.make("tentou/Fall-v0", scenario=scenario, control_period=0.02)
    env.action_space.seed(1)
    obs, info = env.reset(seed=1)
    action = env.action_space.sample()
    total, steps, done = 0.0, 0, False
    while not done:
        if policy == "every-step":
            action = env.action_space.sample()
        obs, reward, terminated, truncated, info = env.step(action)
        assert reward <= 0.0 and np.isfinite(obs).all() and env.observation_space.contains(obs)
        total += reward
        steps += 1
        done = terminated or truncated
    assert not info["nonfinite"] and steps == int(np.ceil(info["time"] / 0.02 - 1e-9))
    if policy == "held":
        assert terminated and info["time"] < scenario.duration      # it came to rest
    else:
        assert terminated or info["time"] == pytest.approx(scenario.duration)
    assert -total == pytest.approx(info["damage"], rel=1e-12) and info["damage"] > 0


def test_scenario_reflex_is_the_cli_fall(cli, tmp_path, scenario):
    """Targets and gains left at the scenario's: the fall of tentou fall, bit for bit."""
    cli("fall", SCENARIO, "-o", tmp_path)
    batch = _core.Batch(scenario._core, 3, 2)
    for i in range(3):
        batch.reset(i)
    status = np.asarray(batch.array("status"))
    while (status == 0).any():
        batch.step(7)                                       # any period: the same steps
    assert (status == 1).all()                              # at rest, as the command stopped
    body = report_body(tmp_path / "report.yaml")[1]
    assert all(batch.report(i) == body for i in range(3))
    assert np.array_equal(np.asarray(batch.state(2).array("q")), scenario.fall().state.q)


def test_vector_env_threads_and_autoreset(scenario):
    def run(threads):
        env = FallVectorEnv(scenario, num_envs=4, threads=threads, control_period=0.05,
                            push_jitter=0.3)
        env.action_space.seed(3)
        obs, _ = env.reset(seed=7)
        trace, ended = [obs], np.zeros(4, bool)
        for _ in range(50):
            obs, rew, term, trunc, info = env.step(env.action_space.sample())
            assert (rew[ended] == 0).all() and not (term | trunc)[ended].any()
            ended = term | trunc
            trace.append(obs)
        return np.array(trace), ended
    one, _ = run(1)
    two, _ = run(2)
    assert np.array_equal(one, two)                         # threads never change results
    assert not np.array_equal(one[-1, 0], one[-1, 1])       # jittered pushes: bodies differ
    env = gymnasium.make_vec("tentou/Fall-v0", num_envs=2, vectorization_mode="vector_entry_point",
                             scenario=scenario)
    obs, _ = env.reset(seed=0)
    assert obs.shape == (2, 2 * scenario.model.ndof + 13)
