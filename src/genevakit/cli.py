"""Command line: ``genevakit COMMAND ...``.

Commands are registered below with the module that implements them; a module is imported
only when its command runs, so ``genevakit --version`` and ``--help`` stay fast and always
work. Every command module provides ``add_arguments(parser)`` and ``run(args) -> int``.
User errors (:class:`~genevakit.errors.GenevaError`) become one line on stderr and exit code 2.
"""

from __future__ import annotations

import argparse
import importlib
import os
import signal
import sys
import threading
from collections.abc import Sequence
from typing import Any

from .errors import GenevaError

#: command name -> (implementing module, one-line help)
COMMANDS: dict[str, tuple[str, str]] = {
    "design": ("genevakit.commands.design", "synthesise a design: summary, contours, plots"),
    "laws": ("genevakit.commands.laws", "print the motion-law table (peak factors)"),
    "simulate": ("genevakit.commands.simulate",
                 "simulate one index motion with clearance, contact and friction"),
    "compare": ("genevakit.commands.compare",
                "classic vs combined dynamics side by side (the paper's Table 2)"),
    "cad": ("genevakit.commands.cad", "wheel and driver outlines, checks, DXF/SVG/GIF export"),
    "size": ("genevakit.commands.size", "drive torque, contact stress, pin, bearings, wear"),
    "report": ("genevakit.commands.report", "one self-contained HTML report (plots, checks, CAD)"),
    "serve": ("genevakit.commands.serve", "the live designer in the browser (local web app)"),
    "study": ("genevakit.commands.study",
              "design studies: sweep, tolerance Monte Carlo, optimise"),
    "engagement": ("genevakit.commands.engagement",
                   "impact-free engagement study: spikes vs clearance, brake, locking play"),
}


#: command name -> (extra, import names) it cannot run without, checked before any work
REQUIRES: dict[str, tuple[str, tuple[str, ...] | None]] = {
    "report": ("web", ("plotly", "jinja2")),
    "serve": ("web", None),
    "study": ("study", ("pyarrow",)),
}


class _Version(argparse.Action):
    """``--version``, looked up only when asked for (importlib.metadata costs ~0.1 s)."""

    def __call__(self, parser: argparse.ArgumentParser, namespace: argparse.Namespace,
                 values: object, option_string: str | None = None) -> None:
        from . import __version__

        print(f"genevakit {__version__}")
        from ._kernels import BACKEND, REASON  # which compiled kernels run, and why
        print(f"kernels: {'AOT module' if BACKEND == 'aot' else 'numba JIT'} ({REASON})")
        parser.exit(0)


class _Parser(argparse.ArgumentParser):
    def error(self, message: str) -> None:  # type: ignore[override]
        self.exit(2, f"{self.prog}: error: {message}\n")


def _add_commands(parser: argparse.ArgumentParser, argv: Sequence[str]) -> None:
    sub = parser.add_subparsers(dest="command", metavar="COMMAND")
    wanted = next((a for a in argv if not a.startswith("-")), None)
    for name, (module_name, help_text) in COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        p.set_defaults(_module=module_name)
        if name == wanted:  # import only the module of the command that runs
            try:
                module = importlib.import_module(module_name)
            except ModuleNotFoundError as exc:
                if exc.name and exc.name.startswith("genevakit"):
                    parser.exit(2, f"genevakit: error: command {name!r} is not available\n")
                raise
            module.add_arguments(p)


def main(argv: Sequence[str] | None = None) -> int:
    """Run the CLI; returns the exit code (0 ok, 1 a check failed, 2 bad input).

    Parameters
    ----------
    argv : sequence of str or None, optional
        The command line without the program name. Default None: ``sys.argv[1:]``.

    Returns
    -------
    int
        The exit code: 0 ok, 1 a check failed, 2 bad input.
    """
    args_list = list(sys.argv[1:] if argv is None else argv)
    parser = _Parser(prog="genevakit", description=__doc__.splitlines()[0] if __doc__ else None)
    parser.add_argument("--version", action=_Version, nargs=0, help="show the version and exit")
    _add_commands(parser, args_list)
    try:
        args = parser.parse_args(args_list)
    except SystemExit as exc:
        return int(exc.code or 0) if isinstance(exc.code, int) else 2
    if not getattr(args, "command", None):
        print(f"genevakit: error: a command is needed, one of {', '.join(COMMANDS)} "
              f"(genevakit --help says what each does)", file=sys.stderr)
        return 2
    previous = _terminate_like_interrupt()
    try:
        if args.command in REQUIRES:
            from .extras import require

            extra, modules = REQUIRES[args.command]
            require(extra, f"genevakit {args.command}", modules)
        module = importlib.import_module(args._module)
        return int(module.run(args))
    except GenevaError as exc:
        print(f"genevakit {args.command}: error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f"genevakit {args.command}: interrupted", file=sys.stderr)
        return 130
    except BrokenPipeError:  # the reader of stdout left (`| head`): stop quietly
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())  # the interpreter's final flush goes nowhere
        return 1
    finally:
        if previous is not None:
            signal.signal(signal.SIGTERM, previous)


def _on_sigterm(signum: int, frame: object) -> None:
    raise KeyboardInterrupt


def _terminate_like_interrupt() -> Any:
    """Make SIGTERM raise KeyboardInterrupt, as Ctrl-C does, so that a terminated run cleans
    up (output sets, temporary files) like an interrupted one. Returns the previous handler
    (None when not in the main thread, where signals cannot be set)."""
    if threading.current_thread() is not threading.main_thread():
        return None
    return signal.signal(signal.SIGTERM, _on_sigterm)


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
