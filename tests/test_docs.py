"""The examples in the docs work as written: a newcomer can copy them."""

from __future__ import annotations

import re
import shutil

from engine.scene import load_scene
from tests.conftest import ROOT


def yaml_blocks(path) -> list[str]:
    return re.findall(r"```yaml\n(.*?)```", path.read_text(), flags=re.DOTALL)


def test_scene_format_example_loads(tmp_path):
    block = yaml_blocks(ROOT / "docs" / "scene-format.md")[0]
    shutil.copytree(ROOT / "data" / "head", tmp_path / "head")
    scene_file = tmp_path / "scene.yaml"
    scene_file.write_text(block)
    scene = load_scene(scene_file)
    assert [d.name for d in scene.spec.deformers] == ["brow_R", "lip_corner_R"]
    assert all(b.count > 0 for b in scene.bases)


def python_blocks(path) -> list[str]:
    return re.findall(r"```python\n(.*?)```", path.read_text(), flags=re.DOTALL)


def test_plugin_tutorial_runs_in_render(tmp_path):
    """docs/plugins.md step 1-2: the tutorial's plugin, named by a trusted scene, moves the brow in a render."""
    import os
    import subprocess
    import sys

    import numpy as np
    from PIL import Image

    (tmp_path / "my_plugin.py").write_text(python_blocks(ROOT / "docs" / "plugins.md")[0])
    scene = (ROOT / "data" / "default.yaml").read_text()
    # the tutorial's sed: point the copied scene's relative paths back into the checkout
    scene = scene.replace(": head/", f": {ROOT}/data/head/").replace(": facs.yaml", f": {ROOT}/data/facs.yaml")
    (tmp_path / "scene.yaml").write_text(scene + "systems: [my_plugin:SineBrows]\n")
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(tmp_path)])}
    images = []
    for extra in (["--trust"], []):
        out = tmp_path / f"out{len(images)}.png"
        result = subprocess.run([sys.executable, "-m", "game", "render", str(tmp_path / "scene.yaml"), "--out",
                                 str(out), "--size", "128x128", "--frames", "30", "--no-plugins", *extra],
                                capture_output=True, text=True, env=env, cwd=tmp_path, timeout=120)
        assert result.returncode == 0, result.stderr
        images.append(np.asarray(Image.open(out)).astype(int))
    assert "was not run" in result.stderr and "--trust" in result.stderr
    assert np.abs(images[0] - images[1]).max() > 30, "the trusted plugin must move the brow"
