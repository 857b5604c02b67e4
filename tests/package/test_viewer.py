"""MuJoCo's interactive viewer runs terradyn scenes after `import terradyn`, here under Xvfb (a
virtual X display; scripts/debian-packages.txt installs xvfb) with GLFW: the passive viewer
steps SandBot on the grains and stays open."""
import os
import shutil
import subprocess
import sys

SCRIPT = r"""
import os
import mujoco
import mujoco.viewer
import terradyn

m = mujoco.MjModel.from_xml_path(terradyn.scene_path("sandbot"))
d = mujoco.MjData(m)
with mujoco.viewer.launch_passive(m, d) as viewer:
    for _ in range(300):
        mujoco.mj_step(m, d)
        viewer.sync()
    running = viewer.is_running()
print(running, terradyn.bed_state(m, d).active_elements > 0, round(d.time, 3), flush=True)
# mujoco 4.0.1's passive viewer crashes while the interpreter shuts down under Xvfb, with or
# without terradyn (a bare model does the same): leave without that teardown.
os._exit(0)
"""


def test_passive_viewer_steps_a_terradyn_scene_under_xvfb(tmp_path):
    assert shutil.which("xvfb-run"), "xvfb is missing: scripts/setup.sh installs it"
    out = subprocess.run(["xvfb-run", "-a", "-s", "-screen 0 1280x720x24", sys.executable, "-c",
                          SCRIPT], capture_output=True, text=True, timeout=180, cwd=tmp_path,
                         env=dict(os.environ, MUJOCO_GL="glfw"))
    assert out.returncode == 0, out.stderr
    assert out.stdout.split() == ["True", "True", "0.3"]
