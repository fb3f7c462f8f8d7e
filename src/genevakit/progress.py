"""Progress on stderr (tqdm), shown on a terminal only.

One bar for every long run of the command line and of the studies, three ways to feed it:

- as a callback of the fraction done (``Progress("simulate combined")`` is passed as the
  ``progress`` of :meth:`genevakit.Geneva.simulate`): ``simulate combined:  37%|███▋ | ...``,
  with what is being done when the caller says (``progress(fraction, message)``, as
  :func:`genevakit.report.write_report` calls it);
- by counts (a study's evaluations): ``Progress(400, ..., unit="eval")``, ``update(n)``, with
  the rate and the time left counted over this run's work only (not what ``done`` reused);
- by named phases (``genevakit cad``): ``phase("DXF")`` ends the running phase and starts the
  next, ``genevakit cad:  50%|█████ | 4/8 [00:03, DXF]``.

On anything but a terminal nothing is printed (in a pipe or a log an error stays the one line
on stderr), and a terminal that goes away (a closed pipe, a hung-up session) silences the bar
instead of failing the run. The final line stays on screen when the bar was shown; a run
shorter than ``delay`` shows nothing.
"""

from __future__ import annotations

import sys
from typing import IO, Any

#: Seconds of running before the first line of a bar fed by fractions or counts. [s]
DELAY_S = 1.0
#: Least seconds between two redraws. [s]
EVERY_S = 0.5
#: Characters of the bar itself.
BAR_WIDTH = 24


class _QuietStream:
    """A stream whose write and flush errors (a closed pipe, a hung-up terminal) end output."""

    def __init__(self, stream: Any) -> None:
        self.stream = stream
        self.broken = False

    def write(self, s: str) -> int:
        if self.broken:
            return len(s)
        try:
            return int(self.stream.write(s) or 0)
        except (OSError, ValueError):  # EPIPE, EIO, or "I/O operation on closed file"
            self.broken = True
            return len(s)

    @property
    def encoding(self) -> str:
        return str(getattr(self.stream, "encoding", None) or "ascii")

    def flush(self) -> None:
        if self.broken:
            return
        try:
            self.stream.flush()
        except (OSError, ValueError):
            self.broken = True


def is_terminal(stream: Any) -> bool:
    """Whether ``stream`` is an open terminal (where progress is shown).

    Parameters
    ----------
    stream : file-like
        A text stream, e.g. ``sys.stderr``.

    Returns
    -------
    bool
        ``stream.isatty()``; False if it has no ``isatty`` or asking fails (a closed file).
    """
    try:
        return bool(stream.isatty())
    except (AttributeError, OSError, ValueError):
        return False


class Progress:
    """A progress bar on stderr through tqdm, on a terminal only.

    Parameters
    ----------
    label : str
        The text before the bar, e.g. ``"simulate combined"`` or ``"study (sweep)"``.
    total : float, optional
        Units of work (default 1.0: the bar is fed fractions by calling it).
    unit : str, optional
        Name of a unit of work for the rate, e.g. ``"eval"`` (default "": no count or rate
        shown, a percentage and the time left).
    done : float, optional
        Work already done, e.g. evaluations reused by ``--resume`` (default 0): counted in
        the total done, not in the rate.
    phases : sequence of str, optional
        The names of the run's phases, in order (default none); the bar then counts phases
        and shows the running one's name (:meth:`phase`); ``total`` is their number.
    delay : float, optional
        Seconds before the first line (default :data:`DELAY_S`; 0 for phases). [s]
    every : float, optional
        Least seconds between two redraws (default :data:`EVERY_S`). [s]
    stream : file-like, optional
        Where to print; default ``sys.stderr``. Nothing is printed unless it is a terminal.
    show : bool, optional
        False: print nothing whatever the stream (default True); the counts are kept.
    """

    def __init__(self, label: str, total: float = 1.0, *, unit: str = "", done: float = 0,
                 phases: tuple[str, ...] | list[str] | None = None, delay: float | None = None,
                 every: float = EVERY_S, stream: IO[str] | None = None,
                 show: bool = True) -> None:
        self.label = label
        self.phases = tuple(phases or ())
        self.total = float(len(self.phases)) if self.phases else float(total)
        self.stream = sys.stderr if stream is None else stream
        self.shown = show and is_terminal(self.stream)
        self._done = float(done)
        self._phase = -1
        self._bar: Any = None
        if not self.shown:
            return
        from tqdm import tqdm

        class _Bar(tqdm):
            monitor_interval = 0  # no monitor thread writing behind the run's back

        bar = "{l_bar}{bar:" + str(BAR_WIDTH) + "}| "
        if self.phases:
            fmt = bar + "{n_fmt}/{total_fmt} [{elapsed}{postfix}]"
        elif unit:
            fmt = bar + "{n_fmt}/{total_fmt} [{elapsed}<{remaining}, {rate_fmt}]"
        else:
            fmt = bar + "[{elapsed}<{remaining}{postfix}]"
        wait = (0.0 if self.phases else DELAY_S) if delay is None else delay
        self._bar = _Bar(total=_count(self.total), initial=_count(done), desc=label,
                         unit=unit or "it",
                         file=_QuietStream(self.stream), delay=wait, mininterval=every,
                         miniters=0, smoothing=0, leave=True, bar_format=fmt, ascii=None,
                         dynamic_ncols=False)

    @property
    def done(self) -> float:
        """The work done so far, ``done`` of the constructor included."""
        return self._done

    def rate(self) -> float:
        """The work done per second in this run (not counting ``done`` of the constructor).

        Returns
        -------
        float
            The rate [units of work / s]; 0 when the bar is not shown (no clock is kept) or no
            time has passed.
        """
        if self._bar is None:
            return 0.0
        d = self._bar.format_dict
        return (d["n"] - d["initial"]) / d["elapsed"] if d["elapsed"] > 0 else 0.0

    def __call__(self, fraction: float, message: str | None = None) -> None:
        """Set the fraction done (a callback of the runs that report one).

        Parameters
        ----------
        fraction : float
            The fraction of the work done, in [0, 1]; 1 ends the bar (its final line).
        message : str, optional
            What is being done, shown after the bar (the ``progress(fraction, message)``
            callbacks of the report and the live designer); default None: none.
        """
        if message is not None and self._bar is not None:
            self._bar.set_postfix_str(message, refresh=False)
        step = min(max(float(fraction), 0.0), 1.0) * self.total - self._done
        if step > 0:
            self.update(step)
        if fraction >= 1.0:
            self.close()

    def update(self, n: float = 1, *, total: float | None = None) -> None:
        """Count ``n`` more units of work done and redraw if due.

        Parameters
        ----------
        n : float, optional
            Work finished since the last call (default 1).
        total : float, optional
            A new total of work (None: unchanged).
        """
        self._done += n
        if total is not None:
            self.total = float(total)
        if self._bar is None:
            return
        if total is not None:
            self._bar.total = _count(self.total)
        self._bar.update(_count(n))

    def phase(self, name: str) -> None:
        """End the running phase (if any) and start the one called ``name``.

        Parameters
        ----------
        name : str
            The phase's name; one of ``phases`` (another name is shown too, counted as the
            next).
        """
        if self._phase >= 0:
            self._done += 1
            if self._bar is not None:
                self._bar.n = _count(self._done)
        self._phase += 1
        if self._bar is not None:
            self._bar.set_postfix_str(name, refresh=False)
            if self._bar.format_dict["elapsed"] >= self._bar.delay:
                self._bar.refresh()
                self._bar.last_print_t = self._bar._time()  # shown: close() prints its end

    def close(self) -> None:
        """Show the final count (a bar that was shown) and end its line; later calls do
        nothing. A bar of phases shows them all done."""
        self._end(finished=True)

    def _end(self, finished: bool) -> None:
        if self._bar is None:
            return
        if self.phases:
            if finished:
                self._done = max(self._done, self.total)
                self._bar.n = _count(self._done)
            self._bar.set_postfix_str("done" if finished else "stopped", refresh=False)
        bar, self._bar = self._bar, None
        bar.close()

    def __enter__(self) -> Progress:
        return self

    def __exit__(self, exc_type: type[BaseException] | None, *exc: object) -> None:
        self._end(finished=exc_type is None)  # an interrupted run's bar ends where it stood


def _count(x: float) -> float:
    """``x`` as an int when it is whole (so that tqdm prints ``7/10``, not ``7.0/10.0``)."""
    return int(x) if float(x).is_integer() else float(x)
