"""The ``mimika`` command: parses the command line and dispatches to a subcommand (``game.commands``).

Every user-facing failure prints ``mimika: file:line: message`` (or ``--option: message``) and exits 2 with
no traceback; ``--debug`` shows one.
"""

from __future__ import annotations

import argparse
import logging
import os
import sys
import traceback
from collections.abc import Callable

from engine.core.errors import MimikaError
from engine.core.log import log
from game.commands import check, dataset, edit, export, head, render, rig, say
from game.options import common_parents

EXIT_USAGE = 2
COMMANDS = (edit, check, render, say, rig, head, export, dataset)  # in the order `mimika --help` lists them


class _Parser(argparse.ArgumentParser):
    """argparse exits 2 on bad usage already; this keeps its message on one 'mimika:' line."""

    def error(self, message: str) -> None:  # type: ignore[override]
        self.print_usage(sys.stderr)
        print(f"mimika: {message}", file=sys.stderr)
        raise SystemExit(EXIT_USAGE)


def build_parser() -> argparse.ArgumentParser:
    common, plugins = common_parents()
    parser = _Parser(prog="mimika", description="A muscle-driven facial-expression editor.", parents=[common])
    sub = parser.add_subparsers(dest="command", parser_class=_Parser)
    for command in COMMANDS:
        command.add_parser(sub, common, plugins)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = list(sys.argv[1:] if argv is None else argv)
    names = {c.__name__.rsplit(".", 1)[-1] for c in COMMANDS}
    if argv[:1] == ["--debug"] and len(argv) > 1 and argv[1] in names:  # `mimika --debug check …`
        argv = [argv[1], "--debug", *argv[2:]]
    if not argv or argv[0].startswith("-") and argv[0] not in ("-h", "--help"):
        argv = ["edit", *argv]
    if argv[0] == "head":  # argparse's REMAINDER drops a leading option (`head --check`): hand over directly
        return head.main(argv[1:])
    parser = build_parser()
    args = parser.parse_args(argv)
    if args.command is None:
        args = parser.parse_args(["edit"])
    if args.debug:
        log.setLevel(logging.DEBUG)  # plugin tracebacks are logged at debug level
    func: Callable[[argparse.Namespace], int] = args.func
    try:
        return func(args)
    except MimikaError as exc:
        if args.debug:
            traceback.print_exc()
        for line in str(exc).splitlines() or [""]:  # several errors of a file: one line each
            print(f"mimika: {line}", file=sys.stderr)
        return EXIT_USAGE
    except KeyboardInterrupt:
        return 130
    except BrokenPipeError:  # `mimika check … | head`: the reader left; not an error worth a traceback
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 0
