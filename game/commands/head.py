"""``mimika head``: regenerate the bundled parametric head (its own options: docs/head.md)."""

from __future__ import annotations

import argparse


def add_parser(sub: argparse._SubParsersAction, common: argparse.ArgumentParser,
               plugins: argparse.ArgumentParser) -> None:
    head = sub.add_parser("head", parents=[common], help="regenerate the bundled parametric head", add_help=False)
    head.add_argument("rest", nargs=argparse.REMAINDER)
    head.set_defaults(func=run)


def run(args: argparse.Namespace) -> int:
    return main(args.rest)


def main(argv: list[str]) -> int:
    import game.head

    return game.head.main(argv)
