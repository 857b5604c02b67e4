"""Every scene in scenes/ loads from Python after mujoco.mj_loadPluginLibrary (what MuJoCo's
Python viewer needs: `python -m mujoco.viewer --mjcf=scenes/NAME.xml` after loading the plugin),
and steps for 0.3 s with a finite state and finite forces (what each scene's forces must be is
tested with its app: tests/plugin, tests/sandbot, tests/swimmer, tests/drag)."""
import os
from pathlib import Path

import mujoco
import numpy as np
import pytest

PLUGIN = os.environ.get("TERRADYN_PLUGIN")
ROOT = Path(os.environ.get("TERRADYN_ROOT", Path(__file__).resolve().parents[2]))
SCENES = sorted((ROOT / "scenes").glob("*.xml"))


@pytest.fixture(scope="module", autouse=True)
def plugin():
    assert PLUGIN, "set TERRADYN_PLUGIN to the path of libterradyn.so"
    mujoco.mj_loadPluginLibrary(PLUGIN)


def test_there_are_scenes():
    assert len(SCENES) >= 4, SCENES


@pytest.mark.parametrize("scene", SCENES, ids=[s.stem for s in SCENES])
def test_scene_loads_and_steps(scene):
    m = mujoco.MjModel.from_xml_path(str(scene))
    assert m.nplugin >= 1, f"{scene.name}: no plugin instance"
    d = mujoco.MjData(m)
    for _ in range(int(round(0.3 / m.opt.timestep))):
        mujoco.mj_step(m, d)
        assert np.all(np.isfinite(d.qpos)) and np.all(np.isfinite(d.qvel))
        assert np.all(np.isfinite(d.qfrc_passive))
