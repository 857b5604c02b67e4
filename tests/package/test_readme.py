"""The README's Python section runs as written: each ```python block in a fresh interpreter of
this environment (where the package is installed), from an empty folder; every `# prints: TEXT`
comment is the line the block prints there, in order."""
import re
import subprocess
import sys

import pytest

from conftest import ROOT


def python_blocks():
    readme = (ROOT / "README.md").read_text()
    section = re.search(r"^## Python\n(.*?)(?=^## )", readme, re.M | re.S)
    assert section, "the README has no '## Python' section"
    return re.findall(r"^```python\n(.*?)^```", section.group(1), re.M | re.S)


BLOCKS = python_blocks()


def test_the_section_has_its_examples():
    assert len(BLOCKS) >= 4
    assert any("terradyn.add_bed" in b for b in BLOCKS)
    assert any("rollout.rollout" in b for b in BLOCKS)
    assert any("terradyn/SandBot-v0" in b for b in BLOCKS)
    assert any("@ray.remote" in b for b in BLOCKS)


@pytest.mark.parametrize("block", BLOCKS, ids=[f"block{i}" for i in range(len(BLOCKS))])
def test_readme_block_runs_and_prints_what_it_says(block, tmp_path):
    out = subprocess.run([sys.executable, "-c", block], capture_output=True, text=True,
                         cwd=tmp_path, timeout=300)
    assert out.returncode == 0, out.stderr
    expected = re.findall(r"# prints: (.*)$", block, re.M)
    assert out.stdout.splitlines() == expected
