"""The live designer: a Starlette app with a JSON API and a small hand-written page.

Routes (the design travels as the URL query, see :mod:`genevakit.web.state`):

- ``GET /``: the page; ``GET /static/NAME``: its scripts and styles, and plotly.js's basic
  bundle (:data:`PLOTLY_BUNDLE`, shipped with the package: no CDN, works offline)
- ``GET /api/schema``: the controls (keys, units, slider ends) and the base design
- ``GET /api/evaluate?QUERY``: kinematics, contours, checks, figures and the animation data;
  answers are cached by design (a repeated design is not computed again), the figures
  decimated below a pixel (:mod:`genevakit.report.decimate`), and the animation's wheel drawing
  is left out when the request's ``X-Geneva-Geometry`` header names the geometry the page
  already has (e.g. after a change of the crank speed), a figure when its content key
  (``kin.figure_keys``) is in ``X-Geneva-Figures`` (e.g. the motion after a change of the
  clearance)
- ``POST /api/jobs/{dynamics,cad,report}?QUERY``, ``GET /api/jobs/ID`` and
  ``DELETE /api/jobs/ID``: slow tasks with progress, and their cancellation
- ``GET /api/download/design.toml``, ``/api/download/{wheel,driver,assembly}.dxf``,
  ``/api/download/dxf.zip``, ``/api/download/report.html`` (each ``?QUERY``)

Only the server's own names are served, and the API only to its own page, which carries the
server's token (:mod:`.guard`). Every computation of a design (the evaluation, the downloads
but the design file, the jobs) runs in a worker process under a time and a memory budget and
is killed when its client leaves (:mod:`.pool`, :mod:`.tasks`); its result comes back to the
server's caches (:class:`DesignEntry`, the jobs).

Bad input answers 400 with ``{"error": message}``, the message of the
:class:`~genevakit.errors.GenevaError` that the CLI prints; a refused request 400 (Host) or
403 (origin, token), a task over its budget 504 (time) or 503 (memory, busy: with
``Retry-After``), each with one line; any other failure answers 500 with one line (the
traceback goes to the server log, never to the page).
"""

from __future__ import annotations

import asyncio
import contextlib
import io
import json
import logging
import threading
import time
import zipfile
from collections import Counter
from collections.abc import AsyncIterator, Callable, Mapping, Sequence
from concurrent.futures import ThreadPoolExecutor
from importlib import resources
from pathlib import Path
from typing import Any
from urllib.parse import urlencode

import anyio
import anyio.to_thread
from starlette.applications import Starlette
from starlette.middleware import Middleware
from starlette.requests import Request
from starlette.responses import HTMLResponse, JSONResponse, Response
from starlette.routing import Route

from ..errors import GenevaError, ParameterError
from ..geneva import Geneva
from ..io import to_jsonable
from ..lru import LRU
from ..report import assets
from . import state, tasks
from .guard import TOKEN_PARAM, Guard, HostRule, make_token
from .jobs import Job, JobRunner, Work
from .pool import (
    BATCH,
    INTERACTIVE,
    Budgets,
    PoolBusyError,
    Reservation,
    TaskError,
    WorkerPool,
    WorkerTaskFailure,
)
from .tasks import DXF_NAMES, NON_GEOMETRY, content_key, geometry_key

__all__ = ["NON_GEOMETRY", "DesignEntry", "Designer", "content_key", "create_app",
           "geometry_key", "trimmed"]

log = logging.getLogger("genevakit.web")

TASKS = ("dynamics", "cad", "report")
STATIC_TYPES = {".js": "application/javascript; charset=utf-8",
                ".css": "text/css; charset=utf-8", ".html": "text/html; charset=utf-8"}
#: Designs a server keeps (each its validated Geneva, computed nothing, and its answer of
#: about 90 kB): a few minutes of slider moves.
DESIGNS = 256
#: Keys a request's query may hold, and its length: a design has a few dozen. [-, chars]
MAX_QUERY_ITEMS = 200
MAX_QUERY_CHARS = 16_384
#: How often a request that waits for its task checks that its client is still there. [s]
DISCONNECT_POLL_S = 0.1
#: The page's plotly.js: the basic bundle of the plotly.js release the Plotly package ships
#: (scatter, bar and pie traces; the page draws scatter traces only), 1.2 MB instead of the
#: full bundle's 4.8 MB, so that a fresh page compiles it in a fraction of the time (its MIT
#: licence is ``static/plotly-basic.LICENSE``).
PLOTLY_BUNDLE = "plotly-basic.min.js"
#: Placeholder of the token in ``static/index.html``.
TOKEN_PLACEHOLDER = "__GENEVA_TOKEN__"
#: Headers of the page: never cached (it carries this server run's token), never framed.
PAGE_HEADERS = {"Cache-Control": "no-store", "X-Frame-Options": "DENY",
                "Content-Security-Policy": "frame-ancestors 'none'",
                "Referrer-Policy": "same-origin"}


def _static(name: str) -> str:
    return (resources.files("genevakit.web") / "static" / name).read_text(encoding="utf-8")


class DesignEntry:
    """One design of the live designer: its :class:`~genevakit.Geneva`, the design-file
    mapping it was made of (what a worker process gets), and what the server keeps of it:
    the /api/evaluate answer, the report's HTML and the DXF files (computed in workers).

    Parameters
    ----------
    geneva : Geneva
        The design.
    data : mapping, optional
        The design-file mapping it was made of (top-level keys in mm/deg/rpm and optional
        tables); None (default): ``geneva.to_dict()``.
    """

    def __init__(self, geneva: Geneva, data: Mapping[str, Any] | None = None) -> None:
        self.geneva = geneva
        self.data = dict(data) if data is not None else geneva.to_dict()
        self.answer: dict[str, Any] | None = None  #: the /api/evaluate answer
        self.report: str | None = None  #: the report's HTML
        self.dxfs: dict[str, bytes] | None = None  #: wheel.dxf, driver.dxf, assembly.dxf


class Designer:
    """State of one server: the base design, the worker pool and the job runner, and the
    designs it has seen (a bounded LRU of :class:`DesignEntry` keyed by the design's
    content). No worker process starts before the first task (or :meth:`WorkerPool.prestart`
    at the server's start).

    Parameters
    ----------
    base_file : str, optional
        The design file (TOML) the page starts from; None (default): the paper's example.
    budgets : Budgets, optional
        The limits of the heavy work (:class:`~genevakit.web.pool.Budgets`); None (default):
        the defaults.

    Raises
    ------
    GenevaError
        If the design file is bad.
    """

    def __init__(self, base_file: str | None = None, budgets: Budgets | None = None) -> None:
        if base_file is None:
            self.base = Geneva(**state.DEFAULT_DESIGN)
            self.source = "the paper's example (built in)"
        else:
            self.base = Geneva.from_file(base_file)
            self.source = str(base_file)
        self.budgets = budgets or Budgets()
        self.pool = WorkerPool(self.budgets)
        self.jobs = JobRunner(threads=self.pool.capacity(BATCH),
                              abandon_s=self.budgets.job_abandon_s)
        self.designs: LRU[DesignEntry] = LRU(DESIGNS)
        #: Threads that find the valid ranges of the designs evaluated.
        self.ranges_threads = ThreadPoolExecutor(max_workers=2,
                                                 thread_name_prefix="genevakit-ranges")

    # --- state ---------------------------------------------------------------------------
    def design(self, request: Request) -> tuple[DesignEntry, str, str]:
        """(the design's entry, cache key, canonical query) of the request's query (without
        the token); a bad design raises the core's GenevaError.

        Parameters
        ----------
        request : starlette.requests.Request
            The request; its query holds the design keys that differ from the base design
            (:mod:`genevakit.web.state`).

        Returns
        -------
        entry : DesignEntry
            The design's entry, from the cache or new.
        key : str
            The cache key: the design-file mapping as sorted JSON.
        query : str
            The request's query, URL-encoded, without the token.

        Raises
        ------
        ParameterError
            If the query is longer than ``MAX_QUERY_CHARS`` or has more than
            :data:`MAX_QUERY_ITEMS` keys.
        GenevaError
            If the design is bad.
        """
        if len(request.url.query) > MAX_QUERY_CHARS:
            raise ParameterError("query", f"{len(request.url.query)} characters",
                                 f"at most {MAX_QUERY_CHARS}")
        items = [(k, v) for k, v in request.query_params.multi_items() if k != TOKEN_PARAM]
        if len(items) > MAX_QUERY_ITEMS:
            raise ParameterError("query", f"{len(items)} keys", f"at most {MAX_QUERY_ITEMS}")
        data = state.apply_query(self.base.to_dict(), items)
        key = json.dumps(to_jsonable(data), sort_keys=True)
        entry = self.designs.get(key)
        if entry is None:
            entry = self.designs.put(key, DesignEntry(Geneva(**data), data))
        return entry, key, urlencode(items)

    def answer(self, entry: DesignEntry, key: str) -> tuple[dict[str, Any], bool]:
        """The /api/evaluate answer of a design and whether it was made before, computed in
        this process (:func:`genevakit.web.tasks.answer`; the server's routes compute it in a
        worker process instead).

        Parameters
        ----------
        entry : DesignEntry
            The design's entry; its ``answer`` is set.
        key : str
            The design's cache key (:meth:`design`).

        Returns
        -------
        answer : dict
            The /api/evaluate answer.
        cached : bool
            True if the entry held it already.
        """
        if entry.answer is not None:
            return entry.answer, True
        entry.answer = tasks.answer(entry.geneva, key)
        return entry.answer, False

    # --- heavy tasks -----------------------------------------------------------------------
    async def run(self, request: Request, name: str, entry: DesignEntry, key: str,
                  args: Mapping[str, Any] | None = None, lane: str = BATCH) -> Any:
        """Task ``name`` (:mod:`.tasks`) of a design in a worker process, for ``request``
        under the request time budget; the task is killed when the client disconnects.

        Parameters
        ----------
        request : starlette.requests.Request
            The request the task is for (polled for a disconnect every
            :data:`DISCONNECT_POLL_S` s).
        name : str
            The task, one of :data:`genevakit.web.tasks.TASKS`.
        entry : DesignEntry
            The design's entry (its design-file mapping goes to the worker).
        key : str
            The design's cache key (:meth:`design`).
        args : mapping, optional
            The task's further arguments (default none).
        lane : str, optional
            The pool's lane, ``"batch"`` (default) or ``"interactive"``.

        Returns
        -------
        Any
            The task's result (:func:`genevakit.web.tasks.run`).

        Raises
        ------
        PoolBusyError
            If the pool has no place for the task (refused at once).
        TaskError
            If the task refused its input, ran over its budget, was cancelled or lost its
            worker (:mod:`genevakit.web.pool`).
        WorkerTaskFailure
            If the task failed on a bug (its traceback is in the server's log).
        """
        reservation = self.pool.reserve(lane)  # PoolBusyError: refused at once
        gone = threading.Event()

        def call() -> Any:
            """Run the task in the pool (blocking; in a thread): its result."""
            return self.pool.run(reservation, name, key, entry.data, args,
                                 time_budget_s=self.budgets.time_budget_s,
                                 cancelled=gone.is_set)

        async def watch() -> None:
            """Poll the client every DISCONNECT_POLL_S s; once it has gone, cancel the task."""
            while not await request.is_disconnected():
                await anyio.sleep(DISCONNECT_POLL_S)
            gone.set()

        outcome: dict[str, Any] = {}
        try:
            async with anyio.create_task_group() as tg:
                tg.start_soon(watch)
                try:
                    outcome["value"] = await anyio.to_thread.run_sync(call)
                except Exception as exc:  # raised below, outside the task group
                    outcome["error"] = exc
                finally:
                    tg.cancel_scope.cancel()
        finally:
            reservation.release()
        if "error" in outcome:
            raise outcome["error"]
        return outcome["value"]

    def job_work(self, name: str, entry: DesignEntry, key: str, query: str) -> Work:
        """The work of job ``name`` (one of :data:`TASKS`) for a design: its task in a worker
        process under the job time budget; the report is kept for its download.

        Parameters
        ----------
        name : str
            The job's task: ``"dynamics"``, ``"cad"`` or ``"report"``.
        entry : DesignEntry
            The design's entry (the report is kept in it).
        key : str
            The design's cache key (:meth:`design`).
        query : str
            The design's query, for the report's download link.

        Returns
        -------
        callable
            The work for :meth:`JobRunner.submit <genevakit.web.jobs.JobRunner.submit>`:
            ``work(job, reservation, cancelled)`` -> the task's result (for the report its
            download link and size in MB).
        """
        def work(job: Job, reservation: Reservation, cancelled: Callable[[], bool]) -> Any:
            if name == "report" and entry.report is not None:
                reservation.release()
                return self._report_result(entry.report, query)
            args = {"source": f"genevakit serve ({self.source})"} if name == "report" else {}
            result = self.pool.run(reservation, name, key, entry.data, args,
                                   time_budget_s=self.budgets.job_time_budget_s,
                                   budget_option="--job-time-budget-s", progress=job.report,
                                   cancelled=cancelled)
            if name == "report":
                entry.report = result
                return self._report_result(result, query)
            return result

        return work

    @staticmethod
    def _report_result(text: str, query: str) -> dict[str, Any]:
        return {"download": f"/api/download/report.html?{query}",
                "size_mb": round(len(text.encode()) / 1e6, 2)}


def trimmed(ans: dict[str, Any], geometry: str, figures: str) -> dict[str, Any]:
    """``ans`` without what the page has already: the wheel drawing if ``geometry`` names
    its geometry, each figure whose content key is among the space-separated ``figures``
    (the page keeps drawing it: nothing to redraw).

    Parameters
    ----------
    ans : dict
        The /api/evaluate answer of a design.
    geometry : str
        The ``X-Geneva-Geometry`` header: the geometry key of the drawing the page has, or "".
    figures : str
        The ``X-Geneva-Figures`` header: the content keys of the figures the page has,
        separated by spaces, or "".

    Returns
    -------
    dict
        The answer without them; ``ans`` itself when the page has none of them.
    """
    kin = ans["kin"]
    anim = kin.get("animation") or {}
    have = set(figures.split())
    same_geometry = bool(geometry) and anim.get("geometry") == geometry
    same_figures = have & set(kin["figure_keys"].values())
    if not same_geometry and not same_figures:
        return ans
    kin = dict(kin)
    if same_geometry:
        kin["animation"] = {k: v for k, v in anim.items() if k != "wheel_path"}
    kin["figures"] = {k: f for k, f in kin["figures"].items()
                      if kin["figure_keys"][k] not in have}
    return {**ans, "kin": kin}


def _lifespan(g: Designer) -> Callable[[Starlette], Any]:
    @contextlib.asynccontextmanager
    async def lifespan(app: Starlette) -> AsyncIterator[None]:
        g.pool.prestart()
        g.ranges_threads.submit(state.ranges, g.base)  # imports its modules, in the back
        try:
            yield
        finally:
            g.jobs.shutdown()
            g.pool.shutdown()
            g.ranges_threads.shutdown(wait=False, cancel_futures=True)

    return lifespan


def create_app(base_file: str | None = None, *, budgets: Budgets | None = None,
               host: str = "127.0.0.1", allow_hosts: Sequence[str] = ()) -> Starlette:
    """The web app; ``base_file`` is the design the page starts from (default: the paper's
    example); ``budgets`` the limits of its heavy work (:class:`~genevakit.web.pool.Budgets`);
    ``host`` the interface it is served on and ``allow_hosts`` further names it answers to
    (:class:`~genevakit.web.guard.HostRule`). Raises the core's GenevaError if the file is
    bad. ``app.state`` holds the ``designer``, the ``token`` and the ``refused`` counts of
    :class:`~genevakit.web.guard.Guard`.

    Parameters
    ----------
    base_file : str, optional
        The design file (TOML) the page starts from; None (default): the paper's example.
    budgets : Budgets, optional
        The limits of the heavy work; None (default): the defaults.
    host : str, optional
        The interface the app is served on (default ``"127.0.0.1"``).
    allow_hosts : sequence of str, optional
        Further host names the app answers to (default none).

    Returns
    -------
    starlette.applications.Starlette
        The app.

    Raises
    ------
    GenevaError
        If the design file is bad, or a name of ``allow_hosts`` is malformed
        (:class:`~genevakit.errors.ParameterError`).
    """
    g = Designer(base_file, budgets)
    token = make_token()
    hosts = HostRule(host, allow_hosts)
    refused: Counter[str] = Counter()
    plotly_js = _static(PLOTLY_BUNDLE)
    page = _static("index.html").replace(TOKEN_PLACEHOLDER, token)

    async def index(request: Request) -> Response:
        """``GET /``: the designer's page (HTML) with the server's token."""
        return HTMLResponse(page, headers=PAGE_HEADERS)

    async def static(request: Request) -> Response:
        """``GET /static/NAME``: the page's scripts and styles, plotly.js; 404 for another
        name."""
        name = request.path_params["name"]
        if name == PLOTLY_BUNDLE:
            text = plotly_js
        elif name in ("mechanism.js", "report.css"):
            text = assets.static_text(name)
        elif name in ("app.js", "app.css"):
            text = _static(name)
        else:
            return JSONResponse({"error": f"no such file: {name}"}, status_code=404)
        return Response(text, media_type=STATIC_TYPES[Path(name).suffix],
                        headers={"Cache-Control": "max-age=3600"})

    async def schema(request: Request) -> Response:
        """``GET /api/schema``: the controls (keys, units, slider ends) and the base design."""
        out = state.schema(g.base)
        out["source"] = g.source
        return JSONResponse(out)

    async def evaluate(request: Request) -> Response:
        """``GET /api/evaluate?QUERY``: the design's evaluation as JSON, less what the page has.

        Computed in a worker process the first time, from the cache after; the answer adds
        ``cached`` and ``server_ms`` (the server's time in ms), and the ``Server-Timing``
        header splits it: ``design`` (reading and validating the query), ``worker`` (the
        task in a worker process, its round trip included; 0 when cached), ``compute`` (the
        answer's computation in the worker, when it was made) and ``trim`` [ms].
        """
        t0 = time.perf_counter()
        entry, key, _q = g.design(request)  # validation only (~0.1 ms)
        t1 = time.perf_counter()
        cached = entry.answer is not None  # made before: answered at once
        if entry.answer is None:
            # the valid ranges (validation only, a few ms) in a thread of this process
            # while the worker computes the rest
            ranges = g.ranges_threads.submit(state.ranges, entry.geneva)
            ans = await g.run(request, "evaluate", entry, key, lane=INTERACTIVE)
            entry.answer = {**ans, "ranges": await asyncio.wrap_future(ranges)}
        t2 = time.perf_counter()
        ans = trimmed(entry.answer, request.headers.get("x-geneva-geometry", ""),
                      request.headers.get("x-geneva-figures", ""))
        t3 = time.perf_counter()
        compute = 0.0 if cached else float(entry.answer.get("compute_ms", 0.0))
        timing = ", ".join(f"{n};dur={1e3 * dt:.1f}" for n, dt in
                           (("design", t1 - t0), ("worker", t2 - t1),
                            ("compute", 1e-3 * compute), ("trim", t3 - t2)))
        return JSONResponse({**ans, "cached": cached,
                             "server_ms": round(1e3 * (time.perf_counter() - t0), 1)},
                            headers={"Server-Timing": timing})

    async def start_job(request: Request) -> Response:
        """``POST /api/jobs/{dynamics,cad,report}?QUERY``: start a job; JSON of the job (its ID).

        With the header ``X-Geneva-Speculative: 1`` the job is started ahead of a click
        (:mod:`.jobs`): only when no other job runs and a second worker stays free for the
        page's answers, else 202 with ``{"declined": reason}``.
        """
        name = request.path_params["task"]
        if name not in TASKS:
            raise ParameterError("task", name, f"one of {', '.join(TASKS)}")
        entry, key, query = g.design(request)
        speculative = request.headers.get("x-geneva-speculative", "") == "1"
        if speculative and g.pool.budgets.workers < 2:  # the one worker is the page's
            return JSONResponse({"declined": "one worker only"}, status_code=202)
        job = g.jobs.submit(name, key, lambda: g.pool.reserve(BATCH),
                            g.job_work(name, entry, key, query), speculative=speculative)
        if job is None:
            return JSONResponse({"declined": "another job runs"}, status_code=202)
        return JSONResponse(job.to_dict(with_result=False))

    def _no_job() -> Response:
        return JSONResponse({"error": "no such job (the server keeps the last 32)"},
                            status_code=404)

    async def job_status(request: Request) -> Response:
        """``GET /api/jobs/ID``: the job's state, progress and result as JSON; 404 if unknown."""
        job = g.jobs.get(request.path_params["id"])
        return _no_job() if job is None else JSONResponse(job.to_dict())

    async def cancel_job(request: Request) -> Response:
        """``DELETE /api/jobs/ID``: cancel the job; its state as JSON, 404 if unknown."""
        job = g.jobs.cancel(request.path_params["id"])
        return _no_job() if job is None else JSONResponse(job.to_dict(with_result=False))

    def _attachment(body: bytes | str, name: str, media: str) -> Response:
        return Response(body, media_type=media,
                        headers={"Content-Disposition": f'attachment; filename="{name}"'})

    async def design_toml(request: Request) -> Response:
        """``GET /api/download/design.toml?QUERY``: the design as a design file (attachment)."""
        entry, _key, _q = g.design(request)
        text = state.toml_text(entry.geneva.to_dict(),
                               header=f"genevakit design file (from genevakit serve, "
                                      f"base: {g.source})")
        return _attachment(text, "design.toml", "application/toml")

    async def _dxfs(request: Request) -> dict[str, bytes]:
        entry, key, _q = g.design(request)
        if entry.dxfs is None:
            entry.dxfs = await g.run(request, "dxf", entry, key)
        return entry.dxfs

    async def dxf(request: Request) -> Response:
        """``GET /api/download/{wheel,driver,assembly}.dxf?QUERY``: one DXF drawing (attachment)."""
        name = request.path_params["name"]
        if name not in DXF_NAMES:
            raise ParameterError("dxf", name, f"one of {', '.join(DXF_NAMES)}")
        files = await _dxfs(request)
        return _attachment(files[f"{name}.dxf"], f"{name}.dxf", "application/dxf")

    async def dxf_zip(request: Request) -> Response:
        """``GET /api/download/dxf.zip?QUERY``: the three DXF drawings in one ZIP (attachment)."""
        files = await _dxfs(request)
        buf = io.BytesIO()
        with zipfile.ZipFile(buf, "w", zipfile.ZIP_DEFLATED) as zf:
            for n, data in files.items():
                zf.writestr(n, data)
        return _attachment(buf.getvalue(), "geneva_dxf.zip", "application/zip")

    async def report(request: Request) -> Response:
        """``GET /api/download/report.html?QUERY``: the HTML report (attachment; kept for reuse)."""
        entry, key, _q = g.design(request)
        if entry.report is None:
            entry.report = await g.run(request, "report", entry, key,
                                       {"source": f"genevakit serve ({g.source})"})
        return _attachment(entry.report, "geneva_report.html", "text/html; charset=utf-8")

    async def bad_input(request: Request, exc: Exception) -> Response:
        """Answer a GenevaError (bad input) with 400 and ``{"error": message}``."""
        return JSONResponse({"error": str(exc)}, status_code=400)

    async def over_budget(request: Request, exc: Exception) -> Response:
        """Answer a TaskError with its status_code: 504 over time, else 503 (busy: Retry-After)."""
        status = exc.status_code if isinstance(exc, TaskError) else 503
        headers = ({"Retry-After": str(exc.retry_after_s)}
                   if isinstance(exc, PoolBusyError) else None)
        return JSONResponse({"error": str(exc)}, status_code=status, headers=headers)

    async def worker_bug(request: Request, exc: Exception) -> Response:
        """Answer a bug in a worker's task with 500, naming its exception type (and log it)."""
        name = exc.type_name if isinstance(exc, WorkerTaskFailure) else type(exc).__name__
        log.error("%s %s failed in a worker process (%s)", request.method, request.url.path,
                  name)
        return JSONResponse({"error": f"internal error ({name}); see the server log"},
                            status_code=500)

    async def internal(request: Request, exc: Exception) -> Response:
        """Answer any other exception with 500 and one line; the traceback goes to the log."""
        log.error("%s %s failed", request.method, request.url.path, exc_info=exc)
        return JSONResponse({"error": f"internal error ({type(exc).__name__}); see the server "
                                      "log"}, status_code=500)

    routes = [
        Route("/", index),
        Route("/static/{name}", static),
        Route("/api/schema", schema),
        Route("/api/evaluate", evaluate),
        Route("/api/jobs/{task}", start_job, methods=["POST"]),
        Route("/api/jobs/{id}", job_status, methods=["GET"]),
        Route("/api/jobs/{id}", cancel_job, methods=["DELETE"]),
        Route("/api/download/design.toml", design_toml),
        Route("/api/download/dxf.zip", dxf_zip),
        Route("/api/download/report.html", report),
        Route("/api/download/{name}.dxf", dxf),
    ]
    app = Starlette(routes=routes,
                    exception_handlers={GenevaError: bad_input, TaskError: over_budget,
                                        WorkerTaskFailure: worker_bug, Exception: internal},
                    middleware=[Middleware(Guard, token=token, hosts=hosts, refused=refused)],
                    lifespan=_lifespan(g))
    app.state.designer = g
    app.state.token = token
    app.state.refused = refused
    return app
