"""The numpy block reader of OBJ files gives exactly what the line reader gives, or hands the file to it."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from engine.geometry import objfile

ROOT = Path(__file__).resolve().parents[1]

CASES = {
    "quads_and_ngons": "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 2 2 0\nf 1 2 3 4\nf 1 2 3 4 5\n",
    "negative_and_vt": "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nvt 1 0\nvt 1 1\nf -3/-3 -2/-2 -1/-1\n",
    "v_vn": "v 0 0 0\nv 1 0 0\nv 1 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n",
    "groups_and_materials": ("v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\ng a\nusemtl red\nf 1 2 3\nusemtl blue\n"
                             "f 1 3 4\ng b\nf 2 3 4\ng a\nusemtl red\nf 1 2 4\n"),
    "materials_name_parts": "v 0 0 0\nv 1 0 0\nv 1 1 0\nusemtl skin\nf 1 2 3\nusemtl eye\nf 3 2 1\n",
    "degenerate_and_w": "v 0 0 0 1\nv 1 0 0 1\nv 1 1 0 1\nf 1 1 2\nf 1 2 3\n",
    "crlf_and_comments": "# head\r\no skin\r\nv 0 0 0\r\nv 1 0 0\r\nv 1 1 0\r\ns 1\r\nf 1 2 3\r\n",
    "faces_before_vertices_named": "o first\nf 1 2 3\nv 0 0 0\nv 1 0 0\nv 1 1 0\no second\nf 3 2 1\n",
}
FALLBACK = {  # the block reader declines these; the line reader parses or explains them
    "mixed_forms": "v 0 0 0\nv 1 0 0\nv 1 1 0\nvt 0 0\nf 1/1 2 3\n",
    "indented": "v 0 0 0\n  v 1 0 0\nv 1 1 0\nf 1 2 3\n",
    "bad_number": "v 0 0 x\nv 1 0 0\nv 1 1 0\nf 1 2 3\n",
    "out_of_range": "v 0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 4\n",
    "nan": "v 0 0 nan\nv 1 0 0\nv 1 1 0\nf 1 2 3\n",
    "old_mac_line_breaks": "v 0 0 0\rv 1 0 0\rv 1 1 0\rf 1 2 3\r",
    "tab_after_tag": "v\t0 0 0\nv 1 0 0\nv 1 1 0\nf 1 2 3\n",
    "empty_vertex": "v\nv 0 0 0\nv 1 0 0\nv 1 1 0\nf 2 3 4\n",
}


def _same(a: objfile.ObjData, b: objfile.ObjData) -> None:
    assert np.array_equal(a.positions, b.positions) and np.array_equal(a.uvs, b.uvs)
    assert list(a.parts) == list(b.parts)
    for name, part in a.parts.items():
        other = b.parts[name]
        assert (part.line, part.corners_v, part.corners_vt, part.materials) == (
            other.line, other.corners_v, other.corners_vt, other.materials), name
    assert a.warnings == b.warnings


@pytest.mark.parametrize("name", sorted(CASES))
def test_block_reader_equals_line_reader(name: str, tmp_path: Path) -> None:
    path = tmp_path / "m.obj"
    text = CASES[name]
    blocks = objfile._read_obj_blocks(path, text)
    assert blocks is not None, "the block reader should take this file"
    _same(objfile._read_obj_lines(path, text), blocks)


@pytest.mark.parametrize("name", sorted(FALLBACK))
def test_unusual_files_go_to_the_line_reader(name: str, tmp_path: Path) -> None:
    assert objfile._read_obj_blocks(tmp_path / "m.obj", FALLBACK[name]) is None


def test_default_head_same_both_ways() -> None:
    path = ROOT / "data" / "head" / "head.obj"
    text = path.read_text(encoding="utf-8")
    blocks = objfile._read_obj_blocks(path, text)
    assert blocks is not None
    _same(objfile._read_obj_lines(path, text), blocks)
