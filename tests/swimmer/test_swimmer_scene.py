"""scenes/swimmer.xml loads the way users load it (MuJoCo's Python viewer does the same)."""
import os

import mujoco


def test_swimmer_scene_loads_and_steps():
    mujoco.mj_loadPluginLibrary(os.environ["TERRADYN_PLUGIN"])
    m = mujoco.MjModel.from_xml_path(
        os.path.join(os.environ["TERRADYN_ROOT"], "scenes", "swimmer.xml"))
    d = mujoco.MjData(m)
    assert m.nu == 12  # 6 joints, a position and a velocity servo each
    d.qvel[1] = 0.1  # the head moving sideways: the grains push back
    mujoco.mj_forward(m, d)
    assert d.qfrc_passive[1] < 0
    for _ in range(100):
        mujoco.mj_step(m, d)
    assert all(abs(q) < 10 for q in d.qpos)
