"""Run the command line with stderr on a pseudo-terminal (the pty module), as a user sees it."""

from __future__ import annotations

import os
import pty
import subprocess
import sys


def run_with_tty_stderr(args: list[str], timeout: float = 120.0) -> tuple[int, str, str]:
    """Run ``genevakit ARGS`` in a child process, stderr on a pseudo-terminal, stdout on a pipe.

    Parameters
    ----------
    args : list of str
        The command line after ``genevakit``.
    timeout : float, optional
        Seconds to wait for the child once its terminal is closed (default 120 s). [s]

    Returns
    -------
    tuple of (int, str, str)
        The exit code, stdout and everything the terminal received (carriage returns kept).
    """
    master, slave = pty.openpty()
    env = {**os.environ, "MPLBACKEND": "Agg", "COLUMNS": "100"}
    proc = subprocess.Popen([sys.executable, "-m", "genevakit.cli", *args],
                            stdout=subprocess.PIPE, stderr=slave, env=env)
    os.close(slave)
    received = b""
    while True:
        try:
            chunk = os.read(master, 65536)
        except OSError:  # EIO: the child closed its end
            break
        if not chunk:
            break
        received += chunk
    os.close(master)
    out = proc.stdout.read().decode() if proc.stdout else ""
    return proc.wait(timeout=timeout), out, received.decode()


def last_line(tty: str) -> str:
    """The last non-blank line a terminal shows of ``tty`` (redraws split at carriage returns).

    Parameters
    ----------
    tty : str
        What the terminal received.

    Returns
    -------
    str
        Its last non-blank line.
    """
    return [x for x in tty.replace("\n", "\r").split("\r") if x.strip()][-1]
