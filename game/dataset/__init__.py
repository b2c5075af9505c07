"""``mimika dataset``: rendered images of random, anatomically plausible AU combinations, with labels."""

from __future__ import annotations

import argparse


def add_parser(sub: argparse._SubParsersAction, parents: list[argparse.ArgumentParser], default_scene: str) -> None:
    from game.dataset.command import add_parser as add

    add(sub, parents, default_scene)
