"""Atomic output: complete files or none."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from genevakit.errors import OutputError
from genevakit.io import atomic_write, ensure_dir, write_csv, write_json


def test_interrupted_write_leaves_old_file(tmp_path: Path) -> None:
    target = tmp_path / "a.txt"
    target.write_text("old")

    def boom(fh) -> None:  # type: ignore[no-untyped-def]
        fh.write("half")
        raise KeyboardInterrupt

    with pytest.raises(KeyboardInterrupt):
        atomic_write(target, boom)
    assert target.read_text() == "old"
    assert [p.name for p in tmp_path.iterdir()] == ["a.txt"]  # no temporary left behind


def test_csv_and_json(tmp_path: Path) -> None:
    write_csv(tmp_path / "c.csv", {"x_mm": np.array([1.0, 2.5]), "flank": ["+", "-"]})
    assert (tmp_path / "c.csv").read_text().splitlines() == ["x_mm,flank", "1,+", "2.5,-"]
    write_json(tmp_path / "j.json", {"a": np.float64(1.5), "b": float("inf"), "c": np.arange(2)})
    assert '"b": "inf"' in (tmp_path / "j.json").read_text()
    with pytest.raises(OutputError, match="rows"):
        write_csv(tmp_path / "bad.csv", {"a": [1, 2], "b": [1]})


def test_csv_read_back_by_pandas_and_csv(tmp_path: Path) -> None:
    import csv

    import pandas as pd

    big = 2**53 + 1  # exact as an integer, not as a float
    cols = {"t_s": np.array([0.1, float("nan"), float("inf"), -0.0]),
            "n": np.array([big, -1, 0, 7], dtype=np.int64),
            "note": ["plain", "a, with comma", 'a "quote"', "two\nlines"],
            "ok": np.array([True, False, True, False])}
    p = write_csv(tmp_path / "c.csv", cols, fmt="%.15g")
    df = pd.read_csv(p)
    assert list(df.columns) == ["t_s", "n", "note", "ok"]
    assert df["t_s"].iloc[0] == 0.1 and np.isnan(df["t_s"].iloc[1])
    assert df["t_s"].iloc[2] == np.inf
    assert df["n"].tolist() == [big, -1, 0, 7]  # integers written exactly
    assert df["note"].tolist() == cols["note"] and df["ok"].tolist() == [True, False] * 2
    with open(p, newline="") as fh:
        rows = list(csv.reader(fh))
    assert rows[2] == ["nan", "-1", "a, with comma", "False"] and len(rows) == 5
    assert b"\r\n" not in p.read_bytes()  # \n line ends


def test_output_dir_is_a_file(tmp_path: Path) -> None:
    f = tmp_path / "file"
    f.write_text("x")
    with pytest.raises(OutputError, match="not a directory"):
        ensure_dir(f)


def test_written_files_get_the_usual_mode(tmp_path: Path) -> None:
    import os
    import stat

    mask = os.umask(0o022)
    try:
        write_json(tmp_path / "m.json", {})
    finally:
        os.umask(mask)
    assert stat.S_IMODE((tmp_path / "m.json").stat().st_mode) == 0o644


def test_a_signal_while_the_temporary_file_is_made_leaves_nothing(tmp_path, monkeypatch):
    """Ctrl-C (or SIGTERM, which the CLI turns into the same KeyboardInterrupt) arriving at the
    worst moment, just as the temporary file has been made and before anything holds its
    name, is caught where the file is removed again: nothing is left."""
    from genevakit import io as gio

    made = gio._create_empty

    def make_then_interrupt(path):
        made(path)
        raise KeyboardInterrupt  # what Python raises when the signal lands here

    monkeypatch.setattr(gio, "_create_empty", make_then_interrupt)
    with pytest.raises(KeyboardInterrupt):
        with gio.atomic_path(tmp_path / "out.csv") as tmp:
            tmp.write_text("x")
    assert list(tmp_path.iterdir()) == []


def test_a_temporary_name_taken_by_somebody_else_is_left_alone(tmp_path, monkeypatch):
    """A name that already exists is skipped, never removed, and the next is used."""
    from genevakit import io as gio

    taken = tmp_path / ".out.taken.tmp.csv"
    taken.write_text("theirs")
    names = iter([taken, tmp_path / ".out.mine.tmp.csv"])
    monkeypatch.setattr(gio, "_temporary_names", lambda *a: names)
    with gio.atomic_path(tmp_path / "out.csv") as tmp:
        tmp.write_text("mine")
    assert taken.read_text() == "theirs" and (tmp_path / "out.csv").read_text() == "mine"
    assert sorted(p.name for p in tmp_path.iterdir()) == [".out.taken.tmp.csv", "out.csv"]
