"""The examples in the docs work as written: a newcomer can copy them."""

from __future__ import annotations

import re
import shutil

from engine.scene.build import load_scene
from tests.conftest import ROOT
from tests.test_editor import display as display  # the virtual screen fixture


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


def block_with(path, language: str, marker: str) -> str:
    blocks = re.findall(rf"```{language}\n(.*?)```", path.read_text(), flags=re.DOTALL)
    return next(b for b in blocks if marker in b)


def test_zone_shape_tutorial_is_one_short_module():
    source = block_with(ROOT / "docs" / "plugins.md", "python", "BUMP = DeformerType")
    assert len(source.strip().splitlines()) < 60


def test_zone_shape_tutorial_installed_as_a_package_works_everywhere(tmp_path, display):
    """docs/plugins.md's bump shape, pip-installed as written: check, render (moved and outlined), export
    (its morph target) and the editor window all know the new shape."""
    import json
    import os
    import subprocess
    import sys

    import numpy as np
    from PIL import Image

    doc = ROOT / "docs" / "plugins.md"
    package = tmp_path / "my-bump"
    package.mkdir()
    (package / "my_bump.py").write_text(block_with(doc, "python", "BUMP = DeformerType"))
    (package / "pyproject.toml").write_text(block_with(doc, "toml", "mimika.deformers"))
    site = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "-q", "--no-deps", "--no-build-isolation", "--no-index",
                    "--target", str(site), str(package)], check=True, capture_output=True, timeout=300)
    assert (site / "my_bump.py").is_file()
    scene = (ROOT / "data" / "default.yaml").read_text()
    scene = scene.replace(": head/", f": {ROOT}/data/head/").replace(": facs.yaml", f": {ROOT}/data/facs.yaml")
    zone = block_with(doc, "yaml", "shape: bump")
    (tmp_path / "scene.yaml").write_text(scene.replace("\nzones:\n", "\nzones:\n" + zone, 1))
    env = {**os.environ, "PYTHONPATH": os.pathsep.join([str(ROOT), str(site)])}

    def mimika(*args: str, display_name: str | None = None) -> subprocess.CompletedProcess:
        run_env = env if display_name is None else {**env, "DISPLAY": display_name}
        result = subprocess.run([sys.executable, "-m", "game", *args], capture_output=True, text=True, env=run_env,
                                cwd=tmp_path, timeout=300)
        assert result.returncode == 0 and "Traceback" not in result.stderr, result.stderr
        return result

    check = mimika("check", "scene.yaml")
    assert re.search(r"zone\s+cheek_R\s+bump\s+\d+ vertices\s+keys Y/U", check.stdout), check.stdout
    assert "installed deformer kind bump from bump (my_bump:BUMP)" in check.stdout

    images = {}
    for name, extra in (("rest", []), ("lifted", ["--set", "cheek_R=1"]), ("outlined", ["--zones"])):
        mimika("render", "scene.yaml", "--out", f"{name}.png", "--size", "256x256", "--no-plugins", *extra)
        images[name] = np.asarray(Image.open(tmp_path / f"{name}.png")).astype(int)
    moved = np.abs(images["lifted"] - images["rest"]).max(axis=2) > 10  # a lifted patch: shading, little outline
    outlined = np.abs(images["outlined"] - images["rest"]).max(axis=2) > 20
    assert moved.sum() > 30 and outlined.sum() > 30, "the bump must move the cheek and draw its outline"
    rows, cols = np.nonzero(moved)
    assert rows.min() > 256 * 0.4 and cols.max() < 256 * 0.6, "only the person's right cheek may move"

    mimika("export", "scene.yaml", "--out", "head.glb")
    data = (tmp_path / "head.glb").read_bytes()
    length = int.from_bytes(data[12:16], "little")
    gltf = json.loads(data[20:20 + length])
    targets = [n for mesh in gltf["meshes"] for n in mesh.get("extras", {}).get("targetNames", [])]
    assert "cheek_R" in targets

    edit = mimika("edit", "scene.yaml", "--frames", "20", "--no-plugins", "--size", "320x240",
                  display_name=display)
    assert "no overlay" not in edit.stderr and "20 frames, " in edit.stdout


def test_free_form_zone_example_loads(tmp_path):
    """docs/scene-format.md's ellipse and polygon zones, pasted into the bundled scene's zones, load and select."""
    block = block_with(ROOT / "docs" / "scene-format.md", "yaml", "shape: polygon")
    scene = (ROOT / "data" / "default.yaml").read_text()
    scene = scene.replace(": head/", f": {ROOT}/data/head/").replace(": facs.yaml", f": {ROOT}/data/facs.yaml")
    path = tmp_path / "scene.yaml"
    path.write_text(scene.replace("\nzones:\n", "\nzones:\n" + block, 1))
    loaded = load_scene(path)
    kinds = {d.name: d.type for d in loaded.spec.deformers}
    assert kinds["cheek_R"] == "ellipse" and kinds["chin_zone"] == "polygon"
    assert all(b.count > 0 for b in loaded.bases)
