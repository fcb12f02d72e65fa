"""Command line: ``woundheal run | observe | track | params``.

Each subcommand lives with its concept; this module only wires them. A subcommand module
exposes ``add_subparser(subparsers)`` which registers its parser and sets ``func``.
"""
from __future__ import annotations

import argparse
import importlib
import sys

# module path of each subcommand group; imported lazily so `woundheal --help` stays fast
_SUBCOMMANDS = [
    "woundheal.run_cli",
    "woundheal.observables.cli",
    "woundheal.tracker.cli",
]


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="woundheal", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for mod in _SUBCOMMANDS:
        try:
            m = importlib.import_module(mod)
        except ModuleNotFoundError as e:  # a subcommand not built yet in this tree
            if e.name and e.name.startswith("woundheal"):
                continue
            raise
        m.add_subparser(sub)
    return parser


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    return int(args.func(args) or 0)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
