"""mujoco.rollout steps terradyn scenes in threads (one MjData per thread, the plugin's instance
data is per MjData): 1 and several threads give bit-identical trajectories."""
import mujoco
import numpy as np
from mujoco import rollout

import terradyn


def initial_states(m, n):
    """n different full-physics states (plugin_state included) of the scene's initial state."""
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    d = mujoco.MjData(m)
    rng = np.random.default_rng(1)
    states = []
    for _ in range(n):
        mujoco.mj_resetData(m, d)
        d.qvel[:] = rng.uniform(-0.2, 0.2, m.nv)
        x = np.empty(mujoco.mj_stateSize(m, spec))
        mujoco.mj_getState(m, d, x, spec)
        states.append(x)
    return np.array(states)


def test_sandbot_rollouts_are_identical_on_1_and_4_threads():
    m = mujoco.MjModel.from_xml_path(terradyn.scene_path("sandbot"))
    nbatch, nstep = 8, 300
    x0 = initial_states(m, nbatch)
    t = np.arange(nstep) * m.opt.timestep
    ctrl = np.stack([np.outer(np.sin((8 + k) * t), np.ones(m.nu)) * (k + 1) for k in range(nbatch)])
    one, _ = rollout.rollout(m, [mujoco.MjData(m)], x0, ctrl)
    four, _ = rollout.rollout(m, [mujoco.MjData(m) for _ in range(4)], x0, ctrl)
    assert np.all(np.isfinite(one))
    assert np.array_equal(one, four)
    # The legs were in the grains, and the trajectories differ from each other.
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, one[0, -1], mujoco.mjtState.mjSTATE_FULLPHYSICS)
    mujoco.mj_forward(m, d)
    assert terradyn.bed_state(m, d).active_elements > 0
    assert not np.array_equal(one[0], one[1])


def test_penetration_rollout_matches_serial_stepping():
    m = mujoco.MjModel.from_xml_path(terradyn.scene_path("penetration"))
    x0 = initial_states(m, 1)
    ctrl = np.full((1, 2000, m.nu), -0.01)
    states, _ = rollout.rollout(m, [mujoco.MjData(m) for _ in range(3)], np.tile(x0, (3, 1)),
                                np.tile(ctrl, (3, 1, 1)))
    d = mujoco.MjData(m)
    mujoco.mj_setState(m, d, x0[0], mujoco.mjtState.mjSTATE_FULLPHYSICS)
    for _ in range(2000):
        d.ctrl[:] = -0.01
        mujoco.mj_step(m, d)
    x = np.empty_like(x0[0])
    mujoco.mj_getState(m, d, x, mujoco.mjtState.mjSTATE_FULLPHYSICS)
    assert np.array_equal(states[0, -1], x) and np.array_equal(states[2, -1], x)
