"""CSV writing: ``genevakit.io.write_csv`` (pandas ``DataFrame.to_csv``) against a per-row
writer (a ``%`` format per value, a line per row), on the commands' big files.

Run: ``make bench`` (all benchmarks) or ``.venv/bin/python benchmarks/bench_csv.py``.
The files: a contour CSV at the largest ``design --samples`` (100 000 points x 9 columns,
``%.10g``), ``motion.csv`` (2001 x 10) and a simulated time series (``%.15g``, 19 columns, one
integer). Both writers fill a file each round, interleaved (a disturbance of the shared machine
hits both alike); the best of the rounds is reported, and the two files are compared byte for
byte.
"""

from __future__ import annotations

import tempfile
from collections.abc import Mapping
from pathlib import Path
from typing import Any

import numpy as np

from genevakit import Geneva
from genevakit.commands.columns import in_degrees
from genevakit.io import atomic_write, write_csv

from timing import best_of_interleaved

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "paper_packinghouse.toml"


def per_row_csv(path: Path, columns: Mapping[str, Any], fmt: str = "%.10g") -> Path:
    """The baseline: a ``%`` format per value, the values joined into a line per row."""
    names = list(columns)
    cols = [np.asarray(columns[n]) for n in names]

    def fill(fh: Any) -> None:
        fh.write(",".join(names) + "\n")
        numeric = [c.dtype.kind in "fiu" for c in cols]
        for i in range(len(cols[0])):
            fh.write(",".join((fmt % c[i]) if num else str(c[i])
                              for c, num in zip(cols, numeric, strict=True)) + "\n")

    return atomic_write(path, fill, newline="")


def main() -> None:
    g = Geneva.from_file(EXAMPLE)
    contour = g.contours("combined", 100_000).to_columns_mm()
    state = g.program("combined").sample(2001)
    motion = in_degrees({"crank_angle_deg": state.to_dict()["crank_angle_deg"],
                         "time_s": state.time, **{f"combined_{k}": v for k, v in
                                                  state.to_dict().items()
                                                  if k not in ("crank_angle_deg", "time_s")}})
    series = in_degrees(g.simulate("combined").to_columns())
    cases = [("contour CSV, 100 000 x 9", contour, "%.10g", 5),
             ("motion.csv, 2001 x 10", motion, "%.10g", 20),
             (f"time series, {len(series['time_s'])} x {len(series)}", series, "%.15g", 20)]
    print("CSV writing, best of interleaved rounds: pandas to_csv vs the per-row writer")
    with tempfile.TemporaryDirectory() as tmp:
        for label, cols, fmt, rounds in cases:
            a, b = Path(tmp) / "pandas.csv", Path(tmp) / "rows.csv"
            t = best_of_interleaved(
                {"pandas": lambda a=a, c=cols, f=fmt: write_csv(a, c, fmt=f),
                 "rows": lambda b=b, c=cols, f=fmt: per_row_csv(b, c, f)}, rounds)
            same = a.read_bytes() == b.read_bytes()
            print(f"  {label:34s} pandas {t['pandas'] * 1e3:8.1f} ms   per-row "
                  f"{t['rows'] * 1e3:8.1f} ms   per-row/pandas {t['rows'] / t['pandas']:5.2f}"
                  f"   {a.stat().st_size / 1e6:6.2f} MB, files {'identical' if same else 'DIFFER'}")


if __name__ == "__main__":
    main()
