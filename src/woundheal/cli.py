"""Command line: ``woundheal run | observe | track | params``.

Each subcommand lives with its concept; this module only wires them. A subcommand module
exposes ``add_subparser(subparsers)`` which registers its parser and sets ``func``.

Bad input ends in one line on stderr, ``woundheal <command>: error: <what, naming the file>``,
and exit status 2: argparse's own errors (one line here, not usage + error), a subcommand's
:class:`CLIError`, and any ``OSError`` of reading or writing a file (not a traceback).
"""
from __future__ import annotations

import argparse
import importlib
import sys

# module path of each subcommand group; imported lazily so `woundheal --help` stays fast
_SUBCOMMANDS = [
    "woundheal.model.cli",
    "woundheal.observables.cli",
    "woundheal.tracker.cli",
]


class CLIError(Exception):
    """Bad input to a subcommand; :func:`main` prints it as one line and exits 2."""


class _Parser(argparse.ArgumentParser):
    """argparse's errors as one line (the subparsers are built from this class too)."""

    def error(self, message):
        self.exit(2, f"{self.prog}: error: {message} (see `{self.prog} --help`)\n")


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="woundheal", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    for mod in _SUBCOMMANDS:
        try:
            m = importlib.import_module(mod)
        except ModuleNotFoundError as e:  # a subcommand not built yet in this tree
            if e.name and e.name.startswith("woundheal"):
                continue
            raise
        m.add_subparser(sub)
    parser.subcommands = sub.choices  # name -> its parser
    return parser


def os_error_message(e: OSError) -> str:
    """``<file>: <reason>`` of an OSError (both files of a failed rename)."""
    reason = e.strerror or str(e)
    if e.filename is None:
        return reason
    if getattr(e, "filename2", None):
        return f"{e.filename} -> {e.filename2}: {reason}"
    return f"{e.filename}: {reason}"


def main(argv=None) -> int:
    parser = build_parser()
    args, extra = parser.parse_known_args(argv)
    if extra:  # reported by the subcommand's parser, so the line names the subcommand
        parser.subcommands.get(args.command, parser).error(f"unrecognized arguments: {' '.join(extra)}")
    if not getattr(args, "func", None):
        parser.print_help()
        return 2
    prog = f"woundheal {args.command}"
    try:
        return int(args.func(args) or 0)
    except CLIError as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
    except OSError as e:  # a file the command reads or writes: the file and the reason
        print(f"{prog}: error: {os_error_message(e)}", file=sys.stderr)
    return 2


def entry() -> int:
    """The ``woundheal`` program: :func:`main`, then the exit without the interpreter's last
    garbage-collector passes over the whole heap (numba's and xarray's objects: from the end of
    main() to the process's exit 0.39 s without, 0.07 s with, median of 5 ``woundheal run``,
    2026-12-23). Not in :func:`main`, which tests and other programs call in their own process."""
    code = main()
    end_of_process()
    return code


def end_of_process() -> None:
    """Move every live object to the collector's permanent generation: a process that is about to
    exit then skips the collections of its shutdown (the objects are freed by reference count
    as usual). Call only as a program's last statement."""
    import gc

    gc.freeze()


if __name__ == "__main__":  # pragma: no cover
    # `python -m woundheal.cli`: run the imported module's main, whose CLIError is the one the
    # subcommands raise (this file's __main__ copy has its own class)
    from woundheal.cli import entry as _entry

    sys.exit(_entry())
