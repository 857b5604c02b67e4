"""The README's quoted demo numbers are the demo's output (issue #15: numbers are generated,
never typed). Runs terradyn_sandbot --demo with and without medium memory and compares the four
speeds the README quotes, at the README's precision."""
import os
import pathlib
import re
import subprocess

ROOT = pathlib.Path(os.environ.get("TERRADYN_ROOT", pathlib.Path(__file__).resolve().parents[2]))
PLUGIN = os.environ.get("TERRADYN_PLUGIN", "")
APP = pathlib.Path(PLUGIN).parent.parent / "bin" / "terradyn_sandbot" if PLUGIN else None


def demo_speeds(*extra):
    out = subprocess.run([str(APP), "--demo", *extra], capture_output=True, text=True,
                         timeout=300)
    assert out.returncode == 0, out.stderr
    return [float(v) for v in re.findall(r"phi = 0\.\d+ \([a-z ]+\):\s+(-?[\d.]+) cm/s",
                                         out.stdout)]


def test_readme_demo_numbers_match_the_demo():
    assert APP and APP.exists(), "set TERRADYN_PLUGIN (the app lives in ../bin beside the library)"
    readme = (ROOT / "README.md").read_text()
    plain = re.search(r"ratio: (-?[\d.]+) and (-?[\d.]+) cm/s, ×([\d.]+)", readme)
    memory = re.search(r"\(`--memory on`\): (-?[\d.]+) and (-?[\d.]+) cm/s", readme)
    assert plain and memory, "the README's demo sentence changed: update this test"
    loose, close = demo_speeds()
    assert [float(plain.group(1)), float(plain.group(2))] == [round(loose, 2), round(close, 2)]
    assert float(plain.group(3)) == round(close / loose, 2)
    loose_m, close_m = demo_speeds("--memory", "on")
    assert [float(memory.group(1)), float(memory.group(2))] == [round(loose_m, 2),
                                                                round(close_m, 2)]
