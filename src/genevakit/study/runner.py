"""``run_study``: a study file in, a :class:`StudyResult` out.

The study's kind (:mod:`.sweep`, :mod:`.montecarlo`, :mod:`.optimize`) says which designs to
evaluate and what to make of the records; the :class:`Batch` below evaluates lists of
designs through the executor, one numbered record each, reusing what the store already holds.
"""

from __future__ import annotations

import os
import sys
import time
from collections.abc import Callable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..errors import OutputError
from ..progress import Progress
from .executor import Executor, auto_chunk_size, split
from .spec import StudySpec, as_spec
from .store import Store

if TYPE_CHECKING:
    import pandas as pd


def _same(a: Any, b: Any) -> bool:
    if isinstance(a, float | np.floating) or isinstance(b, float | np.floating):
        return bool(np.float64(a).tobytes() == np.float64(b).tobytes())
    return bool(a == b)


class Batch:
    """Evaluates lists of designs: numbers them in order of request, skips those the store
    holds (after checking that their inputs are the same), runs the rest in chunks.

    Called with a list of changes (dotted keys -> values), it returns one record per change,
    in order; it raises :class:`~genevakit.errors.OutputError` if a stored record has other
    inputs than the one asked for.

    Parameters
    ----------
    spec : StudySpec
        The study: its base design, kinds and compute.
    store : Store
        Where the records are kept (and reused from).
    executor : Executor
        Where the chunks run.
    progress : ~genevakit.progress.Progress
        Updated with the number of records of each finished chunk.
    chunk_size : int, optional
        Evaluations per chunk; None (default): :func:`~.executor.auto_chunk_size`.
    on_chunk : callable, optional
        Called with each finished chunk's records, after they are stored (default None).
    """

    def __init__(self, spec: StudySpec, store: Store, executor: Executor, progress: Any,
                 chunk_size: int | None = None,
                 on_chunk: Callable[[list[dict[str, Any]]], None] | None = None) -> None:
        self.spec = spec
        self.store = store
        self.executor = executor
        self.progress = progress
        self.chunk_size = chunk_size
        self.on_chunk = on_chunk
        self.next_index = 0
        self.computed = 0
        self.chunks = 0
        self.compute_time_s = 0.0

    def __call__(self, points: list[dict[str, Any]]) -> list[dict[str, Any]]:
        first = self.next_index
        indices = list(range(first, first + len(points)))
        self.next_index += len(points)
        todo = []
        for i, p in zip(indices, points, strict=True):
            if self.store.has(i):
                row = self.store.get(i)
                if not all(k in row and _same(row[k], v) for k, v in p.items()):
                    raise OutputError(f"stored evaluation {i} has other inputs than this run "
                                      f"asks for ({p}): the stored study is not this one")
            else:
                todo.append((i, p))
        if todo:
            size = self.chunk_size or auto_chunk_size(len(todo), self.executor.n_workers)
            chunks = split(todo, size)
            t0 = time.perf_counter()
            self.executor.run(chunks, self.spec.base, self.spec.kinds, self.spec.compute,
                              self._done)
            self.compute_time_s += time.perf_counter() - t0
        return [self.store.get(i) for i in indices]

    def _done(self, rows: list[dict[str, Any]]) -> None:
        self.store.write_chunk(rows)
        self.computed += len(rows)
        self.chunks += 1
        self.progress.update(len(rows))
        if self.on_chunk is not None:
            self.on_chunk(rows)


@dataclass
class StudyResult:
    """The records of a study (one row per evaluation) and their analysis.

    ``analysis`` is the kind's result (:class:`~.sweep.SweepAnalysis`,
    :class:`~.montecarlo.MonteCarloAnalysis` or :class:`~.optimize.OptimizeAnalysis`), each
    with ``to_dict()`` and ``format()``.

    Parameters
    ----------
    spec : StudySpec
        The study that was run.
    frame : pandas.DataFrame
        One row per evaluation, ordered by index (inputs, status, error, metrics).
    analysis : SweepAnalysis or MonteCarloAnalysis or OptimizeAnalysis
        The kind's analysis.
    stats : dict, optional
        The run's statistics: mode, workers, computed, reused, chunks, wall_time_s and
        compute_time_s [s], evaluations_per_s, worker_busy_s and worker_cpu_s [s],
        overhead_fraction [-], unreadable_chunks. Default empty.
    files : list of pathlib.Path, optional
        The files written (default none).
    """

    spec: StudySpec
    frame: pd.DataFrame
    analysis: Any
    stats: dict[str, Any] = field(default_factory=dict)
    files: list[Path] = field(default_factory=list)

    def to_frame(self) -> pd.DataFrame:
        """One row per evaluation, ordered by index (inputs, status, error, metrics).

        Returns
        -------
        pandas.DataFrame
            A copy of ``frame``.
        """
        return self.frame.copy()

    def to_dict(self) -> dict[str, Any]:
        """Kind, evaluation count, run statistics, the analysis and the files written, as a dict.

        Returns
        -------
        dict
            ``kind``, ``evaluations``, ``stats``, ``analysis`` (its ``to_dict()``) and
            ``files`` (as strings), JSON-ready.
        """
        return {"kind": self.spec.kind, "evaluations": len(self.frame), "stats": self.stats,
                "analysis": self.analysis.to_dict(), "files": [str(f) for f in self.files]}

    def format(self) -> str:
        """The run's head line (counts, mode, time, failures) and the analysis, for the terminal.

        Returns
        -------
        str
            The lines, times in s.
        """
        s = self.stats
        head = (f"{self.spec.kind} study: {len(self.frame)} evaluations "
                f"({s['computed']} computed, {s['reused']} reused) on {s['mode']} "
                f"({s['workers']} worker(s)) in {s['wall_time_s']:.1f} s")
        if s["computed"]:
            head += f", {s['evaluations_per_s']:.1f} evaluations/s"
            if s["mode"] != "serial":
                head += f" (workers idle or scheduling {100 * s['overhead_fraction']:.0f} %)"
        errors = int((self.frame["status"] != "ok").sum()) if len(self.frame) else 0
        head += f"; {errors} failed design(s)" if errors else "; every design evaluated"
        for note in s.get("unreadable_chunks", ()):
            head += f"\nan unreadable chunk was computed again: {note}"
        return head + "\n" + self.analysis.format()


def run_study(spec_or_path: StudySpec | Mapping[str, Any] | str | os.PathLike[str],
              out: str | os.PathLike[str] | None = None, *, workers: int = 1,
              scheduler: str | None = None, resume: bool = False, csv: bool = False,
              chunk_size: int | None = None, progress: bool = False, plots: bool = True,
              on_chunk: Callable[[list[dict[str, Any]]], None] | None = None) -> StudyResult:
    """Run a study (a :class:`StudySpec`, a parsed study mapping or a study file).

    Parameters
    ----------
    spec_or_path : StudySpec, Mapping or path
        The study: validated, as the parsed TOML mapping, or the path of a study file.
    out : path, optional
        Output directory (chunks, results.parquet, analysis, plots); None: in memory only.
    workers : int
        1: a plain loop here; N > 1: a local Dask cluster of N processes.
    scheduler : str, optional
        A running Dask scheduler, ``tcp://host:port``.
    resume : bool
        Continue the study in ``out``: compute only what its chunks lack.
    csv : bool
        Also write results.csv.
    chunk_size : int, optional
        Evaluations per task (default: the study file's, else automatic).
    progress : bool
        Show a progress bar on stderr.
    plots : bool
        Write the kind's PNG figures into ``out``.
    on_chunk : callable, optional
        Called with each finished chunk's rows (after they are stored).

    Returns
    -------
    StudyResult
        The table of every evaluation, the kind's analysis, the run's statistics and the
        files written.

    Raises
    ------
    MissingExtraError
        If pyarrow (the ``study`` extra) is not installed.
    GenevaError
        If the study file or its base design is bad (:class:`~genevakit.errors.DesignError`,
        :class:`~genevakit.errors.ParameterError`), or ``out`` holds another study or
        finished chunks without ``resume`` (:class:`~genevakit.errors.OutputError`).
    """
    from ..extras import require
    from . import montecarlo, optimize, sweep

    require("study", "a design study", ("pyarrow",))
    spec = as_spec(spec_or_path)
    kind_module: Any = {"sweep": sweep, "montecarlo": montecarlo, "optimize": optimize}[spec.kind]
    total = kind_module.expected_evaluations(spec)
    t0 = time.perf_counter()
    executor = Executor(workers, scheduler)
    with executor:  # the workers reached before anything is written
        store = Store(out, spec, resume=resume, csv=csv)
        for note in store.discarded if progress else ():
            print(f"genevakit study: note: an unreadable chunk is computed again: {note}",
                  file=sys.stderr)
        with Progress(f"study ({spec.kind})", total, unit="eval",
                      done=min(store.reused, total), show=progress) as bar:  # ended if stopped
            batch = Batch(spec, store, executor, bar, chunk_size or spec.chunk_size, on_chunk)
            frame, analysis = kind_module.run(spec, batch)
        n_workers = executor.n_workers
        overhead = executor.overhead()
    wall = time.perf_counter() - t0
    stats = {"mode": executor.mode, "workers": n_workers, "computed": batch.computed,
             "reused": len(frame) - batch.computed, "chunks": batch.chunks,
             "wall_time_s": wall, "compute_time_s": batch.compute_time_s,
             "evaluations_per_s": batch.computed / batch.compute_time_s
             if batch.compute_time_s > 0 else 0.0,
             "worker_busy_s": executor.busy_s, "worker_cpu_s": executor.cpu_s,
             "overhead_fraction": overhead, "unreadable_chunks": list(store.discarded)}
    result = StudyResult(spec, frame, analysis, stats)
    if out is not None:
        from ..io import write_json, write_text

        result.files += store.write_results(frame)
        result.files += analysis.write(Path(out))
        result.files.append(write_json(Path(out) / "analysis.json", result.to_dict()))
        result.files.append(write_text(Path(out) / "summary.txt", result.format() + "\n"))
        if plots:
            from .plots import write_figures

            result.files += write_figures(spec, frame, analysis, Path(out))
    return result
