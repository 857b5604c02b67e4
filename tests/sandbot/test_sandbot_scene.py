"""scenes/sandbot.xml from Python: mujoco.mj_loadPluginLibrary, then MjModel.from_xml_path (the
path MuJoCo's Python viewer takes), and a short drop onto the bed."""
import os
from pathlib import Path

import mujoco
import numpy as np

PLUGIN = os.environ.get("TERRADYN_PLUGIN")
ROOT = Path(os.environ.get("TERRADYN_ROOT", Path(__file__).resolve().parents[2]))


def test_sandbot_scene_loads_and_settles_on_the_bed():
    assert PLUGIN, "set TERRADYN_PLUGIN to the path of libterradyn.so"
    mujoco.mj_loadPluginLibrary(PLUGIN)
    m = mujoco.MjModel.from_xml_path(str(ROOT / "scenes" / "sandbot.xml"))
    d = mujoco.MjData(m)
    assert m.nu == 6 and m.nplugin == 1
    assert abs(sum(m.body_mass) - 2.3) < 1e-12
    mujoco.mj_step(m, d, nstep=500)
    assert np.all(np.isfinite(d.qpos))
    assert -0.05 < d.qpos[2] < 0.08
