"""``python -m game.rig.reference OBJ``: print ``game.rig.falloffs.REFERENCE_CM`` for a head as `mimika rig` finds
its landmarks (run on ICT-FaceKit, where the standard rig was tuned). A tool of its own: it rigs a head, and the
rig's writer reads the table, so the table's module must not import the rig."""

from __future__ import annotations

import argparse
from pathlib import Path

import numpy as np

from game.rig.build import rig_head
from game.rig.falloffs import REFERENCE_CM


def main(argv: list[str] | None = None) -> None:
    ap = argparse.ArgumentParser(description="print REFERENCE_CM for a head OBJ (template cm, scene frame)")
    ap.add_argument("obj", type=Path, help="the head to rig")
    args = ap.parse_args(argv)
    rig = rig_head(args.obj, None, None, None, None, lambda *_a, **_k: None)
    print("REFERENCE_CM = {")
    for name in REFERENCE_CM:
        v = rig.frame @ np.asarray(rig.landmarks[name], dtype=np.float64) / rig.scale
        print(f'    "{name}": [{v[0]:.3f}, {v[1]:.3f}, {v[2]:.3f}],')
    print("}")


if __name__ == "__main__":
    main()
