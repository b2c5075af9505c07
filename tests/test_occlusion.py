"""Ambient occlusion (engine/geometry/occlusion.py, face.*): open surfaces stay lit, cavities go dark, whichever
way a mesh is wound; and drawn with real GL, a mouth that has no interior of its own is dark inside when it opens."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
import trimesh
from PIL import Image

from engine.geometry.occlusion import ambient_occlusion, mesh_occlusion
from tests.conftest import ROOT

MAKEHUMAN = ROOT / "tests" / "scenes" / "makehuman.yaml"


def slab_pair(gap: float) -> trimesh.Trimesh:
    """Two 4 x 4 x 0.5 slabs, ``gap`` apart along z, finely subdivided: a crevice between two open sides."""
    slabs = []
    for z in (-(gap + 0.5) / 2, (gap + 0.5) / 2):
        box = trimesh.creation.box((4.0, 4.0, 0.5))
        box.apply_translation((0.0, 0.0, z))
        slabs.append(box)
    mesh = trimesh.util.concatenate(slabs)
    for _ in range(4):
        mesh = mesh.subdivide()
    return mesh


def test_a_convex_surface_sees_all_its_sky():
    sphere = trimesh.creation.icosphere(4)
    ao = ambient_occlusion(sphere.vertices, sphere.faces, sphere.vertex_normals, np.arange(len(sphere.vertices)))
    assert ao.max() < 0.02


def test_a_crevice_is_dark_and_the_outside_open_whichever_way_the_mesh_is_wound():
    mesh = slab_pair(0.2)
    v, n = mesh.vertices, mesh.vertex_normals
    centre = (np.abs(v[:, 0]) < 1.0) & (np.abs(v[:, 1]) < 1.0)
    inner = np.flatnonzero(centre & (np.abs(v[:, 2]) < 0.2))  # the faces looking at each other
    outer = np.flatnonzero(centre & (np.abs(v[:, 2]) > 0.5))  # the faces looking out
    points = np.concatenate([inner, outer])
    ao = ambient_occlusion(v, mesh.faces, n, points)
    assert len(inner) > 20 and len(outer) > 20
    assert ao[: len(inner)].min() > 0.8, "a point between the slabs sees almost none of the sky"
    assert ao[len(inner):].max() < 0.1
    flipped = ambient_occlusion(v, mesh.faces[:, ::-1], -n, points)  # faces and normals wound inward
    assert np.abs(flipped - ao).max() < 1e-9


def test_the_bake_is_kept_in_the_cache(tmp_path):
    sphere = trimesh.creation.icosphere(3)
    v, f, n = sphere.vertices, sphere.faces, sphere.vertex_normals
    receivers = np.arange(0, len(v), 2)
    first = mesh_occlusion(v, f, n, receivers, tmp_path)
    assert len(list(tmp_path.glob("*.npz"))) == 1
    again = mesh_occlusion(v, f, n, receivers, tmp_path)
    assert np.array_equal(first, again) and first.shape == (len(v),)
    assert np.all(first[1::2] == 0.0), "positions that are not receivers are left open"


def _render(out, *extra: str) -> np.ndarray:
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    result = subprocess.run([sys.executable, "-m", "game", "render", str(MAKEHUMAN), "--out", str(out), "--size",
                             "256x256", "--no-plugins", *extra], capture_output=True, text=True, env=env,
                            timeout=300)
    assert result.returncode == 0, result.stderr
    return np.asarray(Image.open(out).convert("RGB")).astype(np.float64)


@pytest.mark.skipif(not MAKEHUMAN.with_name("makehuman_landmarks.yaml").is_file(), reason="no MakeHuman scene")
def test_an_open_mouth_without_an_interior_is_dark_inside(tmp_path):
    """MakeHuman's head has no mouth interior: its lips part onto their own inner skin. Occluded, what the
    opened mouth shows is dark (it was lit like the cheek); what faces the sky, the forehead, is as it was."""
    if not (ROOT.parent / "shared" / "data" / "makehuman_head").is_dir():
        pytest.skip("../shared/data/makehuman_head is not there")
    wide = ("--au", "AU26=1", "--au", "AU25=1")
    rest = _render(tmp_path / "rest.png")
    lit = _render(tmp_path / "lit.png", *wide, "--no-occlusion")
    dark = _render(tmp_path / "dark.png", *wide)
    # the opening: what the open jaw changed; dark there is what the eye reads as a cavity
    changed = np.abs(lit - rest).max(axis=2) > 40
    assert changed.sum() > 300
    black_lit, black_dark = ((changed & (img.mean(axis=2) < 35)).sum() for img in (lit, dark))
    # measured 7 without occlusion, 327 with it, of 957 changed pixels
    assert black_dark > 0.2 * changed.sum() and black_dark > 10 * max(black_lit, 1)
    forehead = (slice(40, 70), slice(100, 156))
    assert np.abs(dark[forehead] - lit[forehead]).mean() < 3.0


def test_datasets_draw_occlusion_when_asked(tmp_path):
    """`mimika dataset --occlusion`: the same samples, darker in the face's hollows (nostrils, the lips' line, the
    ears); off by default, and recorded in dataset.json so a resumed run cannot mix the two."""
    import json

    from game import DEFAULT_SCENE

    out = {}
    for name, extra in (("plain", []), ("occluded", ["--occlusion"])):
        folder = tmp_path / name
        subprocess.run([sys.executable, "-m", "game", "dataset", str(DEFAULT_SCENE), "--out", str(folder), "--count",
                        "2", "--size", "128x128", "--workers", "1", "--quiet", *extra], check=True, cwd=ROOT,
                       capture_output=True, env={**os.environ, "PYTHONPATH": str(ROOT)})
        out[name] = [np.asarray(Image.open(folder / "images" / f"{i:06d}.png").convert("L")).astype(int)
                     for i in range(2)]
        assert json.loads((folder / "dataset.json").read_text()).get("occlusion", False) == bool(extra)
    for plain, occluded in zip(out["plain"], out["occluded"], strict=True):
        assert ((plain - occluded) > 8).sum() > 30, "occlusion darkens some of the face"
        assert ((occluded - plain) > 8).sum() == 0, "and brightens nothing"
