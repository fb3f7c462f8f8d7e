"""Atomic file output: every file is written to a temporary file beside it, then renamed.

An interrupted run therefore leaves either the old file or the complete new one, never a
half-written file. All writers raise :class:`~genevakit.errors.OutputError` on failure.
"""

from __future__ import annotations

import contextlib
import json
import math
import os
import secrets
import tempfile
from collections.abc import Callable, Iterator, Mapping, Sequence
from pathlib import Path
from typing import IO, Any

import numpy as np

from .errors import OutputError


def ensure_dir(path: str | os.PathLike[str]) -> Path:
    """Create directory ``path`` (and parents) if needed.

    Parameters
    ----------
    path : str or os.PathLike
        The directory.

    Returns
    -------
    pathlib.Path
        ``path``, now an existing directory.

    Raises
    ------
    OutputError
        If ``path`` exists and is not a directory, or cannot be created.
    """
    p = Path(path)
    if p.exists() and not p.is_dir():
        raise OutputError(f"output path {str(p)!r} exists and is not a directory")
    try:
        p.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"cannot create output directory {str(p)!r}: {exc.strerror}") from exc
    if not p.is_dir():
        raise OutputError(f"output path {str(p)!r} exists and is not a directory")
    return p


def _temporary_names(directory: Path, prefix: str, suffix: str) -> Iterator[Path]:
    """Names for a temporary file in ``directory``: random, 100 of them at most."""
    for _ in range(100):
        yield directory / f"{prefix}{secrets.token_hex(6)}{suffix}"
    raise FileExistsError(f"no free temporary name in {str(directory)!r}")


def _create_empty(path: Path) -> None:
    """Create ``path`` empty with mode 0666 less the process's umask, as any file the user
    makes (mkstemp's 0600 would need a chmod and that the umask be read, which sets it
    process-wide for a moment); FileExistsError if it exists."""
    os.close(os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o666))


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path in the target's directory; rename it onto ``path`` on success.

    For writers that want a file name (Matplotlib, ezdxf, Pillow). The temporary file keeps the
    target's suffix so that format detection by extension still works.

    Parameters
    ----------
    path : str or os.PathLike
        The file to write (its folder is created if missing).

    Yields
    ------
    pathlib.Path
        A new empty temporary file beside ``path``; renamed onto ``path`` when the block
        finishes, removed if it raises.

    Raises
    ------
    OutputError
        If the temporary file cannot be created or renamed.
    """
    target = Path(path)
    ensure_dir(target.parent)
    tmp_path: Path | None = None
    try:
        for candidate in _temporary_names(target.parent, f".{target.stem}.",
                                          f".tmp{target.suffix}"):
            # named before it exists: an interrupt (Ctrl-C, SIGTERM) from here on, even one
            # arriving as the file has just been made, is caught below and removes it
            tmp_path = candidate
            try:
                _create_empty(candidate)
            except FileExistsError:
                tmp_path = None  # somebody else's: never removed
                continue
            break
        assert tmp_path is not None  # the names end in FileExistsError otherwise
        yield tmp_path
        os.replace(tmp_path, target)
    except OSError as exc:
        if tmp_path is not None:
            tmp_path.unlink(missing_ok=True)
        raise OutputError(f"cannot write {str(target)!r}: {exc}") from exc
    except BaseException:
        if tmp_path is not None:
            tmp_path.unlink(missing_ok=True)
        raise


def atomic_write(path: str | os.PathLike[str], writer: Callable[[IO[str]], object],
                 *, newline: str | None = None) -> Path:
    """Write a text file atomically: ``writer(fh)`` fills it.

    Parameters
    ----------
    path : str or os.PathLike
        The file to write.
    writer : callable
        Called with the open text file (UTF-8) to fill it; its return value is ignored.
    newline : str or None, optional
        Passed to :func:`open` (default None: universal newlines; ``""`` for CSV).

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    with atomic_path(path) as tmp, open(tmp, "w", encoding="utf-8", newline=newline) as fh:
        writer(fh)
    return Path(path)


def write_text(path: str | os.PathLike[str], text: str) -> Path:
    """Write ``text`` to ``path`` atomically.

    Parameters
    ----------
    path : str or os.PathLike
        The file to write.
    text : str
        Its content (written as UTF-8).

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    return atomic_write(path, lambda fh: fh.write(text))


def to_jsonable(obj: Any) -> Any:
    """``obj`` with NumPy values as Python ones, inf as "inf" and NaN as None (JSON-safe).

    Parameters
    ----------
    obj : Any
        A value, possibly nested mappings, lists, tuples and NumPy arrays or scalars.

    Returns
    -------
    Any
        The same structure with mappings as dicts (string keys), tuples and arrays as
        lists, NumPy scalars as Python ones, +-inf as ``"inf"``/``"-inf"`` and NaN as None.
    """
    if isinstance(obj, Mapping):
        return {str(k): to_jsonable(v) for k, v in obj.items()}
    if isinstance(obj, list | tuple):
        return [to_jsonable(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return to_jsonable(obj.tolist())
    if isinstance(obj, np.generic):
        return to_jsonable(obj.item())
    if isinstance(obj, float) and not math.isfinite(obj):
        return None if math.isnan(obj) else ("inf" if obj > 0 else "-inf")
    return obj


def write_json(path: str | os.PathLike[str], data: Any) -> Path:
    """Write ``data`` as indented JSON (NumPy values converted, inf as "inf", NaN as null).

    Parameters
    ----------
    path : str or os.PathLike
        The file to write.
    data : Any
        JSON-able data after :func:`to_jsonable`.

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    text = json.dumps(to_jsonable(data), indent=2, allow_nan=False) + "\n"
    return write_text(path, text)


def write_csv(path: str | os.PathLike[str], columns: Mapping[str, Sequence[Any] | np.ndarray],
              *, fmt: str = "%.10g") -> Path:
    """Write equal-length columns as CSV with a header of column names (units in the names).

    Through pandas (:meth:`pandas.DataFrame.to_csv`) into the atomic temporary file: ``\\n``
    line ends, no index, NaN as ``nan`` and infinities as ``inf``/``-inf`` (as ``%`` formats
    them), a text field quoted only when it holds a comma, a quote or a line break.

    Parameters
    ----------
    path : str or os.PathLike
        The file to write.
    columns : Mapping[str, sequence or numpy.ndarray]
        Column name to values, all of the same length; the order is kept.
    fmt : str, optional
        ``%``-format of floating-point values (default ``"%.10g"``); integers are written
        exactly, other values with :func:`str`.

    Returns
    -------
    pathlib.Path
        ``path``.

    Raises
    ------
    OutputError
        If there are no columns or their lengths differ, or the file cannot be written.
    """
    import pandas as pd

    names = list(columns)
    if not names:
        raise OutputError(f"no columns to write to {str(path)!r}")
    cols = [np.asarray(columns[n]) for n in names]
    n_rows = len(cols[0])
    for n, c in zip(names, cols, strict=True):
        if len(c) != n_rows:
            raise OutputError(f"column {n!r} has {len(c)} rows, expected {n_rows}")
    # floats formatted here, one %-format per value of a Python float: pandas' own
    # float_format path costs about 3 times as much per value on a 100 000-row contour
    # (benchmarks/bench_csv.py); the text is then pandas' to write (quoting, line ends)
    frame = pd.DataFrame({n: np.array([fmt % v for v in c.tolist()], dtype=object)
                          if c.dtype.kind == "f" else c for n, c in zip(names, cols, strict=True)},
                         columns=names, copy=False)

    def fill(fh: IO[str]) -> None:
        frame.to_csv(fh, index=False, na_rep="nan", lineterminator="\n")

    return atomic_write(path, fill, newline="")


def save_figure(fig: Any, path: str | os.PathLike[str], **kwargs: Any) -> Path:
    """Save a Matplotlib figure atomically (a pyplot figure is closed afterwards).

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    path : str or os.PathLike
        The file to write (the format follows its suffix).
    **kwargs : Any
        Passed to :meth:`matplotlib.figure.Figure.savefig` (e.g. ``dpi``).

    Returns
    -------
    pathlib.Path
        ``path``.
    """
    try:
        with atomic_path(path) as tmp:
            fig.savefig(tmp, **kwargs)
    finally:
        import sys

        if "matplotlib.pyplot" in sys.modules:  # only pyplot keeps figures alive
            sys.modules["matplotlib.pyplot"].close(fig)
    return Path(path)


# --- output sets: all files of one run, or none -----------------------------------------------

#: Prefix of the hidden staging folders and set manifests (never part of a set).
STAGING_PREFIX = ".genevakit-staging-"
MANIFEST_PREFIX = ".genevakit-set-"


def file_sha256(path: str | os.PathLike[str]) -> str:
    """Hex SHA-256 of a file's bytes.

    Parameters
    ----------
    path : str or os.PathLike
        The file.

    Returns
    -------
    str
        The SHA-256 digest, 64 hex digits.
    """
    import hashlib

    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 20), b""):
            h.update(chunk)
    return h.hexdigest()


def output_dir_arg(value: Any, option: str = "--out") -> Path:
    """Validate an output-directory option: a non-empty path that is not an existing file.

    Parameters
    ----------
    value : Any
        The option's value (a str or path-like is expected).
    option : str, optional
        The option's name for the error message (default ``"--out"``).

    Returns
    -------
    pathlib.Path
        ``value`` as a path (not created).

    Raises
    ------
    ParameterError
        If ``value`` is not a non-empty path.
    OutputError
        If it names an existing file.
    """
    from .errors import ParameterError

    if not isinstance(value, str | os.PathLike) or not str(value).strip():
        raise ParameterError(option, value, "a directory name (not empty)")
    p = Path(value)
    if p.exists() and not p.is_dir():
        raise OutputError(f"output path {str(p)!r} exists and is not a directory")
    return p


def output_file_arg(value: Any, *inputs: str | os.PathLike[str],
                    option: str = "--out") -> Path:
    """Validate an output-file option: a non-empty path that is not an existing directory
    and not one of the command's ``inputs`` (a command never overwrites what it reads).

    Parameters
    ----------
    value : Any
        The option's value (a str or path-like is expected).
    *inputs : str or os.PathLike
        The command's input files, which the output must not be.
    option : str, optional
        The option's name for the error message (default ``"--out"``).

    Returns
    -------
    pathlib.Path
        ``value`` as a path.

    Raises
    ------
    ParameterError
        If ``value`` is not a non-empty path.
    OutputError
        If it names a directory, lies under a file, or is one of ``inputs``.
    """
    from .errors import ParameterError

    if not isinstance(value, str | os.PathLike) or not str(value).strip():
        raise ParameterError(option, value, "a file name (not empty)")
    p = Path(value)
    if p.is_dir():
        raise OutputError(f"output path {str(p)!r} is a directory, not a file")
    parent = next((q for q in p.absolute().parents if q.exists()), None)
    if parent is not None and not parent.is_dir():
        raise OutputError(f"output path {str(p)!r} lies under {str(parent)!r}, which is a "
                          f"file, not a directory")
    for source in inputs:
        if same_file(p, source):
            raise OutputError(f"output path {str(p)!r} is the command's input "
                              f"{str(source)!r}: it is not overwritten, choose another name")
    return p


def same_file(a: str | os.PathLike[str], b: str | os.PathLike[str]) -> bool:
    """True if ``a`` and ``b`` name the same file (the same existing file, or the same
    absolute path).

    Parameters
    ----------
    a, b : str or os.PathLike
        The two file paths (need not exist).

    Returns
    -------
    bool
        True if both exist and are the same file (:func:`os.path.samefile`), or, when
        either does not exist, if their absolute paths are equal.
    """
    pa, pb = Path(a), Path(b)
    try:
        if pa.exists() and pb.exists():
            return os.path.samefile(pa, pb)
    except OSError:
        pass
    return pa.absolute() == pb.absolute()


class OutputSet:
    """The files one command run writes into ``target`` (see :func:`output_set`).

    ``path`` is the staging folder to write into (``out.path / "x.json"`` or ``out / "x.json"``);
    after the ``with`` block :attr:`written` holds the final paths of what this run wrote, in
    the order written, and :attr:`removed` the files of the same set's previous run that this
    run did not write again (e.g. the plots of a run before ``--no-plots``).

    Parameters
    ----------
    target : pathlib.Path
        The output folder the set is moved into when the ``with`` block finishes.
    staging : pathlib.Path
        The hidden staging folder the files are written into (:attr:`path`).
    name : str
        The set's name; its manifest is ``.genevakit-set-<name>.json`` in ``target``.
    meta : Mapping[str, Any]
        Extra entries of the manifest (e.g. ``design_file`` and ``design_sha256``).
    """

    def __init__(self, target: Path, staging: Path, name: str, meta: Mapping[str, Any]) -> None:
        self.target = target
        self.path = staging
        self.name = name
        self.meta = dict(meta)
        self.written: list[Path] = []
        self.removed: list[Path] = []

    def __truediv__(self, name: str) -> Path:
        return self.path / name

    @property
    def manifest_path(self) -> Path:
        """The set's manifest in the target folder (hidden JSON: design, files, hashes)."""
        return self.target / f"{MANIFEST_PREFIX}{self.name}.json"

    def staged(self) -> list[Path]:
        """The files staged so far (regular files, sorted by modification order).

        Returns
        -------
        list of pathlib.Path
            The regular, non-hidden files of the staging folder, oldest first (by
            modification time, then name).
        """
        files = [p for p in self.path.iterdir() if p.is_file() and not p.name.startswith(".")]
        return sorted(files, key=lambda p: (p.stat().st_mtime_ns, p.name))

    def _commit(self) -> None:
        staged = self.staged()
        hashes = {p.name: file_sha256(p) for p in staged}
        ensure_dir(self.target)
        old = read_manifest(self.target, self.name, verify=False)
        old_files = [] if old is None else list(old.get("files", {}))
        source = self.meta.get("design_file")
        if source:  # the command's input is neither replaced nor removed
            for name in [*hashes, *old_files]:
                if same_file(self.target / name, source):
                    raise OutputError(f"the output {str(self.target / name)!r} is the "
                                      f"command's input {source!r}: it is not overwritten, "
                                      f"choose another output directory")
        manifest = {"set": self.name, **self.meta, "files": hashes}
        # The commit is a handful of renames; signals wait until it is done (POSIX).
        blocked = _block_signals()
        try:
            self.manifest_path.unlink(missing_ok=True)  # the set is incomplete while moving
            for name in old_files:
                if name not in hashes and (self.target / name).is_file():
                    (self.target / name).unlink()
                    self.removed.append(self.target / name)
            for p in staged:
                os.replace(p, self.target / p.name)
                self.written.append(self.target / p.name)
            write_json(self.manifest_path, manifest)
        except OSError as exc:
            raise OutputError(f"cannot move the output set into {str(self.target)!r}: "
                              f"{exc}") from exc
        finally:
            _unblock_signals(blocked)


def _block_signals() -> Any:
    import signal

    if not hasattr(signal, "pthread_sigmask"):  # pragma: no cover - not POSIX
        return None
    return signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT, signal.SIGTERM})


def _unblock_signals(previous: Any) -> None:
    import signal

    if previous is not None:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)


def _existing_ancestor(path: Path) -> Path:
    p = path.absolute()
    while not p.exists():
        p = p.parent
    return p


@contextlib.contextmanager
def output_set(out_dir: str | os.PathLike[str], name: str = "output",
               **meta: Any) -> Iterator[OutputSet]:
    """Write a set of files all at once: into a hidden staging folder, moved into ``out_dir``
    only when the block finishes.

    An error or an interruption (Ctrl-C, SIGTERM via :func:`genevakit.cli.main`) inside the
    block leaves ``out_dir`` as it was -- the earlier complete set, or no folder at all --
    and no staging folder or temporary file. On success the files of the previous run of
    the same set ``name`` that this run did not write are removed, and a hidden manifest
    ``.genevakit-set-<name>.json`` (``meta``, e.g. the design file and its SHA-256, and the
    SHA-256 of every file) is written; :func:`read_manifest` checks a folder against it.

    Several sets may share a folder (``design`` and ``compare`` both write into
    ``out/paper``): give each its own ``name``.

    Parameters
    ----------
    out_dir : str or os.PathLike
        The output folder (created if missing; checked by :func:`output_dir_arg`).
    name : str, optional
        The set's name, default ``"output"``; its manifest is
        ``.genevakit-set-<name>.json``.
    **meta : Any
        Extra entries of the manifest, e.g. ``design_file`` and ``design_sha256``
        (see :func:`design_stamp`).

    Yields
    ------
    OutputSet
        The set to write into (``out / "x.json"``); after the block its :attr:`~OutputSet.written`
        and :attr:`~OutputSet.removed` list the final paths.

    Raises
    ------
    OutputError
        If the folder cannot be created or written, or the set cannot be moved into it.

    Examples
    --------
    >>> with output_set(tmp / "out", "design", design_sha256=h) as out:  # doctest: +SKIP
    ...     write_json(out / "summary.json", data)
    >>> out.written  # doctest: +SKIP
    [PosixPath('.../out/summary.json')]
    """
    target = output_dir_arg(out_dir)
    parent = _existing_ancestor(target.parent)
    if not os.access(parent, os.W_OK):
        raise OutputError(f"cannot create output directory {str(target)!r}: "
                          f"{str(parent)!r} is not writable")
    try:
        staging = Path(tempfile.mkdtemp(prefix=STAGING_PREFIX, dir=parent))
    except OSError as exc:
        raise OutputError(f"cannot create a staging folder in {str(parent)!r}: {exc}") from exc
    out = OutputSet(target, staging, name, meta)
    try:
        yield out
        out._commit()
    finally:
        import shutil

        blocked = _block_signals()  # a second Ctrl-C must not leave the staging folder
        try:
            shutil.rmtree(staging, ignore_errors=True)
        finally:
            _unblock_signals(blocked)


def read_manifest(out_dir: str | os.PathLike[str], name: str, *,
                  verify: bool = True) -> dict[str, Any] | None:
    """The manifest of set ``name`` in ``out_dir`` (None if there is none).

    With ``verify`` every file it names must exist with its recorded SHA-256, else
    :class:`~genevakit.errors.OutputError` (the folder holds a mixed or damaged set).

    Parameters
    ----------
    out_dir : str or os.PathLike
        The output folder.
    name : str
        The set's name (the manifest is ``.genevakit-set-<name>.json``).
    verify : bool, optional
        Check every listed file's SHA-256 (default True).

    Returns
    -------
    dict or None
        The manifest (``"set"``, the set's metadata, and ``"files"``: file name to
        SHA-256), or None if ``out_dir`` holds no manifest of that set.

    Raises
    ------
    OutputError
        If the manifest is unreadable or has no file list, or (with ``verify``) a listed
        file is missing or changed.
    """
    path = Path(out_dir) / f"{MANIFEST_PREFIX}{name}.json"
    if not path.is_file():
        return None
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise OutputError(f"unreadable output-set manifest {str(path)!r}: {exc}") from exc
    if not isinstance(data, dict) or not isinstance(data.get("files"), dict):
        raise OutputError(f"output-set manifest {str(path)!r} has no file list")
    if verify:
        for fname, digest in data["files"].items():
            f = Path(out_dir) / fname
            if not f.is_file() or file_sha256(f) != digest:
                raise OutputError(f"{str(f)!r} does not belong to the output set {name!r} of "
                                  f"{str(out_dir)!r} (missing or changed since it was written)")
    return data


def design_stamp(path: str | os.PathLike[str]) -> dict[str, str]:
    """``{"design_file": ..., "design_sha256": ...}`` of a design file, for a set's manifest.

    Parameters
    ----------
    path : str or os.PathLike
        The design file.

    Returns
    -------
    dict of str to str
        ``design_file`` (the path as given) and ``design_sha256`` (its SHA-256 in hex, or
        ``""`` if the file cannot be read).
    """
    p = Path(path)
    try:
        digest = file_sha256(p)
    except OSError:
        digest = ""
    return {"design_file": str(p), "design_sha256": digest}
