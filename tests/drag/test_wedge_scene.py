"""scenes/wedge_drag.xml loads the way users load it; the wedge, driven forward, feels drag."""
import os

import mujoco


def test_wedge_scene_loads_and_lifts():
    mujoco.mj_loadPluginLibrary(os.environ["TERRADYN_PLUGIN"])
    m = mujoco.MjModel.from_xml_path(
        os.path.join(os.environ["TERRADYN_ROOT"], "scenes", "wedge_drag.xml"))
    d = mujoco.MjData(m)
    d.ctrl[0] = 0.01  # the velocity servo along +x
    for _ in range(200):
        mujoco.mj_step(m, d)
    assert d.qvel[0] > 0.009
    assert d.qfrc_passive[0] < 0  # drag against the motion
