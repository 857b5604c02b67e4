"""terradyn/SandBot-v0: registered on import, passes Gymnasium's env checker, deterministic
reset(seed=...), walks forward under a constant action, renders rgb_array through
mujoco.Renderer (MUJOCO_GL=egl, set by scripts/test.sh)."""
import os

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import terradyn  # noqa: F401  (registers the environment)


def test_registered_on_import():
    assert "terradyn/SandBot-v0" in gymnasium.registry


def test_env_checker_passes():
    env = gymnasium.make("terradyn/SandBot-v0", render_mode="rgb_array", width=160, height=120)
    check_env(env.unwrapped, skip_render_check=os.environ.get("MUJOCO_GL") != "egl")
    env.close()


def rollout(env, seed, steps, action):
    obs, _ = env.reset(seed=seed)
    observations, rewards = [obs], []
    for _ in range(steps):
        obs, reward, terminated, truncated, info = env.step(action)
        assert not terminated and not truncated
        observations.append(obs)
        rewards.append(reward)
    return np.array(observations), np.array(rewards), info


def test_reset_with_a_seed_is_deterministic():
    env = gymnasium.make("terradyn/SandBot-v0")
    action = np.full(6, 0.5, dtype=np.float32)
    a = rollout(env, 3, 20, action)
    b = rollout(env, 3, 20, action)
    c = rollout(env, 4, 20, action)
    assert np.array_equal(a[0], b[0]) and np.array_equal(a[1], b[1])
    assert not np.array_equal(a[0][0], c[0][0])


def test_a_constant_action_walks_forward():
    env = gymnasium.make("terradyn/SandBot-v0")
    # All six legs at 0.5 x 30 = 15 rad/s for 2 s (100 steps of 20 ms).
    _, rewards, info = rollout(env, 0, 100, np.full(6, 0.5, dtype=np.float32))
    assert info["x"] > 0.05  # m forward
    assert np.mean(rewards[50:]) > 0.03  # m/s, less the control cost
    _, _, back = rollout(env, 0, 100, np.full(6, -0.5, dtype=np.float32))
    assert back["x"] < -0.05


@pytest.mark.skipif(os.environ.get("MUJOCO_GL") != "egl", reason="needs MUJOCO_GL=egl")
def test_render_rgb_array():
    env = gymnasium.make("terradyn/SandBot-v0", render_mode="rgb_array", width=160, height=120)
    env.reset(seed=0)
    frame = env.render()
    assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    assert frame.std() > 5  # an image, not a blank
    env.close()
