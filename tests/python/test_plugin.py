"""terradyn.granular from Python: mujoco.mj_loadPluginLibrary into the pinned wheel's MuJoCo."""
import os
from pathlib import Path

import mujoco
import numpy as np
import pytest
from mujoco import rollout

PLUGIN = os.environ.get("TERRADYN_PLUGIN")
ROOT = Path(os.environ.get("TERRADYN_ROOT", Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="module", autouse=True)
def plugin():
    assert PLUGIN, "set TERRADYN_PLUGIN to the path of libterradyn.so"
    mujoco.mj_loadPluginLibrary(PLUGIN)


def test_penetration_scene_steps_and_follows_alpha_p_a_z():
    m = mujoco.MjModel.from_xml_path(str(ROOT / "scenes" / "penetration.xml"))
    d = mujoco.MjData(m)
    plate = m.geom("plate").id
    half = m.geom_size[plate][2]
    area = 4 * m.geom_size[plate][0] * m.geom_size[plate][1]
    alpha_p = 0.254e6  # poppy_seeds at phi = 0.58: Li 2013 loosely packed row
    d.ctrl[0] = -0.01
    checked = 0
    for i in range(5000):
        mujoco.mj_step(m, d)
        if i % 1000 == 999:
            mujoco.mj_forward(m, d)
            depth = -(d.geom_xpos[plate][2] - half)
            assert depth > 0
            assert d.qfrc_passive[0] == pytest.approx(alpha_p * area * depth, rel=1e-3)
            checked += 1
    assert checked == 5


def test_bad_config_fails_to_load_with_the_plugin_message():
    xml = (ROOT / "scenes" / "penetration.xml").read_text().replace(
        'key="phi" value="0.58"', 'key="phi" value="0.9"')
    with pytest.raises(ValueError) as err:
        mujoco.MjModel.from_xml_string(xml)
    text = str(err.value)
    assert "terradyn.granular instance 'bed'" in text
    assert "'phi' = '0.9'" in text and "[0.58, 0.64]" in text


def test_rollout_threads_run_the_native_plugin():
    """mujoco.rollout steps one model in several threads, one MjData each, through the plugin."""
    m = mujoco.MjModel.from_xml_path(str(ROOT / "scenes" / "penetration.xml"))
    spec = mujoco.mjtState.mjSTATE_FULLPHYSICS
    d = mujoco.MjData(m)
    x0 = np.zeros(mujoco.mj_stateSize(m, spec))
    mujoco.mj_getState(m, d, x0, spec)
    ctrl = np.full((4, 3000, m.nu), -0.01)
    datas = [mujoco.MjData(m) for _ in range(2)]
    states, _ = rollout.rollout(m, datas, np.tile(x0, (4, 1)), ctrl)
    assert np.all(np.isfinite(states))
    for k in range(1, 4):
        assert np.array_equal(states[0], states[k])
    # Serial stepping gives the very same trajectory.
    for _ in range(3000):
        d.ctrl[0] = -0.01
        mujoco.mj_step(m, d)
    x = np.zeros_like(x0)
    mujoco.mj_getState(m, d, x, spec)
    assert np.array_equal(states[0, -1], x)
    assert x[1] < x0[1] - 0.02  # the plate went down into the bed


TWO_BEDS = """<mujoco><option timestep="0.001"/>
  <extension><plugin plugin="terradyn.granular">
    <instance name="one"><config key="medium" value="poppy_seeds"/><config key="phi" value="0.6"/>
      <config key="surface" value="0"/><config key="bodies" value="a"/></instance>
    <instance name="two"><config key="medium" value="poppy_seeds"/><config key="phi" value="0.6"/>
      <config key="surface" value="0"/><config key="bodies" value="b"/></instance>
  </plugin></extension>
  <worldbody>
    <body name="a" pos="0 0 -0.01"><freejoint/><geom type="sphere" size="0.02"/></body>
    <body name="b" pos="1 0 -0.01"><freejoint/><geom type="sphere" size="0.02"/></body>
  </worldbody></mujoco>"""


def test_two_instances_reset_their_own_state_and_feel_the_same_grains():
    """Each instance's reset writes its own plugin_state (a second instance's was left unset,
    and the first's reset wrote past the end of plugin_state, before 2026-12-17)."""
    m = mujoco.MjModel.from_xml_string(TWO_BEDS)
    assert list(m.plugin_statenum) == [8, 8] and list(m.plugin_stateadr) == [0, 8]
    d = mujoco.MjData(m)
    d.plugin_state[:] = 7
    mujoco.mj_resetData(m, d)
    one, two = d.plugin_state[:8].copy(), d.plugin_state[8:].copy()
    assert np.array_equal(one, two) and 7 not in one
    # The same sphere in the same grains: the same forces, bit for bit, step after step.
    d.qvel[2] = d.qvel[8] = -0.1
    for _ in range(200):
        mujoco.mj_step(m, d)
        assert np.array_equal(d.qfrc_passive[:6], d.qfrc_passive[6:])
    assert d.qfrc_passive[2] > 0
