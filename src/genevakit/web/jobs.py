"""Background jobs with progress for the slow parts (dynamics, CAD, the report).

A job's task runs in a worker process (:mod:`.pool`) under the job time budget; a thread of
the server waits for it and relays its progress. The page polls ``/api/jobs/{id}`` for the
progress (0..1 and a message) and the result, and cancels a job it no longer wants
(``DELETE /api/jobs/{id}``: its worker is killed); a job whose status nobody asked for during
``abandon_s`` is cancelled too (its page is gone). Results of the same task for the same
design are reused, so a second click costs nothing. A job may be started speculatively
(the page asks for the CAD of a design it has shown for a while, before anyone clicks): such a
job starts only when no other job runs (a stale one is left to finish rather than killed: a
killed worker costs a restart), gives way (is cancelled) when a job somebody asked for
starts, and becomes an ordinary job when it is asked for.
"""

from __future__ import annotations

import logging
import threading
import time
import uuid
from collections import OrderedDict
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from dataclasses import dataclass, field
from typing import Any

from ..errors import GenevaError
from .limits import JOB_ABANDON_S
from .pool import Reservation, TaskCancelledError, WorkerTaskFailure

log = logging.getLogger("genevakit.web")


@dataclass
class Job:
    """One job: ``status`` is ``running`` (also while it waits for a worker), ``done``,
    ``error`` or ``cancelled``.

    Parameters
    ----------
    id : str
        The job's ID (12 hexadecimal digits).
    task : str
        The job's task: ``"dynamics"``, ``"cad"`` or ``"report"``.
    key : str
        The design's cache key (its design-file mapping as sorted JSON).
    status : str, optional
        ``"running"`` (default), ``"done"``, ``"error"`` or ``"cancelled"``.
    progress : float, optional
        Fraction of the work done, 0 .. 1 (default 0). [-]
    message : str, optional
        What the job is doing, for the page (default: queued).
    result : Any, optional
        The result of a ``done`` job (default None).
    error : str, optional
        The one-line error of a failed or cancelled job (default "").
    seen : float, optional
        When its status was last asked for [s, :func:`time.monotonic`]; default now.
    cancel_requested : threading.Event, optional
        Set when the job is no longer wanted; default a new event.
    lock : threading.Lock, optional
        Guards the job's state; default a new lock.
    speculative : bool, optional
        True while nobody has asked for the job: started ahead of a click (default False).
    """

    id: str
    task: str
    key: str
    status: str = "running"
    progress: float = 0.0
    message: str = "queued (waiting for a worker)"
    result: Any = None
    error: str = ""
    seen: float = field(default_factory=time.monotonic)  #: last status request [monotonic s]
    cancel_requested: threading.Event = field(default_factory=threading.Event, repr=False)
    lock: threading.Lock = field(default_factory=threading.Lock, repr=False)
    speculative: bool = False

    def report(self, fraction: float, message: str) -> None:
        """Record the job's progress (clipped to [0, 1], never going back) and its message.

        Parameters
        ----------
        fraction : float
            Fraction of the work done. [-]
        message : str
            What the job is doing, for the page.
        """
        with self.lock:
            self.progress = max(self.progress, min(max(float(fraction), 0.0), 1.0))
            self.message = message

    def to_dict(self, with_result: bool = True) -> dict[str, Any]:
        """The job as JSON for the page: id, task, status, progress, message, error and result.

        Parameters
        ----------
        with_result : bool, optional
            Include the result of a finished job (default True; False: status only, e.g. when
            it starts).

        Returns
        -------
        dict
            The job's state; ``error`` when it failed or was cancelled, ``result`` when done.
        """
        with self.lock:
            out: dict[str, Any] = {"id": self.id, "task": self.task, "status": self.status,
                                   "progress": self.progress, "message": self.message}
            if self.status in ("error", "cancelled"):
                out["error"] = self.error
            if self.status == "done" and with_result:
                out["result"] = self.result
            return out

    def finish(self, status: str, *, result: Any = None, error: str = "") -> None:
        """End a running job with ``status`` (``done``, ``error`` or ``cancelled``); once only.

        Parameters
        ----------
        status : str
            The final status.
        result : Any, optional
            The result of a ``done`` job.
        error : str, optional
            The one-line error of a failed or cancelled job (also its message).
        """
        with self.lock:
            if self.status != "running":
                return
            self.status, self.result, self.error = status, result, error
            if status == "done":
                self.progress, self.message = 1.0, "done"
            else:
                self.message = error


#: A job's work: given the job (its progress, whether it is still wanted) and its place in the
#: worker pool, the result.
Work = Callable[[Job, Reservation, Callable[[], bool]], Any]


class JobRunner:
    """Runs jobs (each its thread, waiting for a worker process); keeps the last ``keep``.

    Parameters
    ----------
    threads : int
        The threads that run jobs (each waits for its worker process).
    keep : int, optional
        The most jobs kept, running or finished (default 32); the oldest are dropped.
    abandon_s : float, optional
        A job whose status nobody asked for during this long is cancelled [s]; default
        :data:`~genevakit.web.limits.JOB_ABANDON_S`.
    """

    def __init__(self, threads: int, keep: int = 32, abandon_s: float = JOB_ABANDON_S) -> None:
        self._pool = ThreadPoolExecutor(max_workers=threads, thread_name_prefix="genevakit-job")
        self._jobs: OrderedDict[str, Job] = OrderedDict()
        self._by_key: dict[tuple[str, str], str] = {}
        self._lock = threading.Lock()
        self._keep = keep
        self.abandon_s = abandon_s

    def submit(self, task: str, key: str, reserve: Callable[[], Reservation],
               work: Work, *, speculative: bool = False) -> Job | None:
        """Start ``work`` unless the same task for the same design ran or runs (then that
        job); ``reserve()`` takes the job's place in the worker pool, or raises
        :class:`~genevakit.web.pool.PoolBusyError` (nothing started). A new job somebody
        asked for cancels the speculative jobs that run for other designs or tasks; a
        speculative one starts only when no other job runs (else None).

        Parameters
        ----------
        task : str
            The job's task, e.g. ``"dynamics"``.
        key : str
            The design's cache key.
        reserve : callable
            Takes the job's place in the worker pool and returns its
            :class:`~genevakit.web.pool.Reservation`.
        work : callable
            The job's work, ``work(job, reservation, cancelled)`` -> its result.
        speculative : bool, optional
            Started ahead of a click (default False): see the module docstring.

        Returns
        -------
        Job or None
            The new job, or the running or finished job of the same task and design (asked
            for now, unless ``speculative``); None if a speculative job was not started.

        Raises
        ------
        PoolBusyError
            If ``reserve()`` finds no place (no job is started).
        """
        with self._lock:
            jid = self._by_key.get((task, key))
            old_job = self._jobs.get(jid) if jid is not None else None
            if old_job is not None and old_job.status in ("running", "done"):
                old_job.seen = time.monotonic()
                old_job.speculative = old_job.speculative and speculative
                return old_job
            running = [j for j in self._jobs.values() if j.status == "running"]
            if speculative and running:
                return None  # another job keeps the worker (a stale speculation finishes)
            for j in running:  # ahead of a click that did not come: gives way to it
                if j.speculative:
                    j.cancel_requested.set()
                    j.finish("cancelled", error="cancelled (started ahead of a click, "
                                                "another job was asked for)")
            reservation = reserve()
            job = Job(uuid.uuid4().hex[:12], task, key, speculative=speculative)
            self._jobs[job.id] = job
            self._by_key[(task, key)] = job.id
            while len(self._jobs) > self._keep:
                _old, oj = self._jobs.popitem(last=False)
                oj.cancel_requested.set()
                if self._by_key.get((oj.task, oj.key)) == oj.id:
                    del self._by_key[(oj.task, oj.key)]
        self._pool.submit(self._run, job, work, reservation)
        return job

    def _wanted(self, job: Job) -> Callable[[], bool]:
        """Whether ``job`` is no longer wanted: cancelled, or nobody asked for it lately."""
        def cancelled() -> bool:
            return (job.cancel_requested.is_set()
                    or time.monotonic() - job.seen > self.abandon_s)
        return cancelled

    def _run(self, job: Job, work: Work, reservation: Reservation) -> None:
        cancelled = self._wanted(job)
        try:
            result = work(job, reservation, cancelled)
        except TaskCancelledError:
            reason = ("cancelled" if job.cancel_requested.is_set()
                      else f"cancelled: nobody asked for it for {self.abandon_s:g} s")
            job.finish("cancelled", error=reason)
        except GenevaError as exc:
            job.finish("error", error=str(exc))
        except Exception as exc:  # a bug: logged with its traceback, the page gets one line
            name = exc.type_name if isinstance(exc, WorkerTaskFailure) else type(exc).__name__
            if not isinstance(exc, WorkerTaskFailure):
                log.exception("job %s (%s) failed", job.id, job.task)
            job.finish("error", error=f"internal error ({name}); see the server log")
        else:
            job.finish("done", result=result)
        finally:
            reservation.release()

    def __len__(self) -> int:
        """Jobs kept (running or finished)."""
        with self._lock:
            return len(self._jobs)

    def get(self, jid: str) -> Job | None:
        """The job ``jid`` (marked as asked for), or None.

        Parameters
        ----------
        jid : str
            The job's ID.

        Returns
        -------
        Job or None
            The job, or None if there is no such job.
        """
        with self._lock:
            job = self._jobs.get(jid)
        if job is not None:
            job.seen = time.monotonic()
        return job

    def cancel(self, jid: str) -> Job | None:
        """Cancel job ``jid`` (its worker is killed within ``pool.POLL_S``); the job, or
        None if there is no such job.

        Parameters
        ----------
        jid : str
            The job's ID.

        Returns
        -------
        Job or None
            The cancelled job (a finished job keeps its status), or None.
        """
        with self._lock:
            job = self._jobs.get(jid)
        if job is not None:
            job.cancel_requested.set()
            job.finish("cancelled", error="cancelled")
        return job

    def find(self, task: str, key: str) -> Job | None:
        """The finished job of ``task`` for design ``key``, if any.

        Parameters
        ----------
        task : str
            The job's task.
        key : str
            The design's cache key.

        Returns
        -------
        Job or None
            The ``done`` job, or None.
        """
        with self._lock:
            jid = self._by_key.get((task, key))
            job = self._jobs.get(jid) if jid else None
        return job if job is not None and job.status == "done" else None

    def shutdown(self) -> None:
        """Cancel every job and stop the threads."""
        with self._lock:
            jobs = list(self._jobs.values())
        for job in jobs:
            job.cancel_requested.set()
        self._pool.shutdown(wait=False, cancel_futures=True)
