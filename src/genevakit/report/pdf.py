"""The report as a PDF (A4 portrait): the HTML printed by headless Chromium.

Chromium lays the page out with the report's print rules (``report.css``: A4, 12 mm
margins, figures and table rows kept whole, headings kept with what follows) and prints
it without its own header and footer. The browser is the system's (``GENEVAKIT_CHROMIUM``,
else ``chromium``, ``chromium-browser``, ``google-chrome`` on the ``PATH``); it runs with a
fresh profile in a temporary folder and no network use of its own.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from ..errors import OutputError
from ..io import atomic_path

#: Where to look for Chromium, in order, after ``$GENEVAKIT_CHROMIUM``.
CHROMIUM_NAMES = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")
#: Headless Chromium's flags: no sandbox (root in containers), no GPU, no network of its own.
CHROMIUM_FLAGS = ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                  "--no-first-run", "--disable-background-networking",
                  "--disable-component-update", "--disable-sync", "--no-pdf-header-footer")
#: How long printing may take before it counts as failed [s].
PRINT_TIMEOUT_S = 180.0


def find_chromium() -> str:
    """The Chromium (or Chrome) executable that prints the PDF.

    Returns
    -------
    str
        Its path: ``$GENEVAKIT_CHROMIUM`` if set, else the first of :data:`CHROMIUM_NAMES`
        on the ``PATH``.

    Raises
    ------
    OutputError
        If no browser is found (the message says how to install one).
    """
    env = os.environ.get("GENEVAKIT_CHROMIUM")
    if env:
        if Path(env).is_file() and os.access(env, os.X_OK):
            return env
        raise OutputError(f"GENEVAKIT_CHROMIUM={env!r} is not an executable file; expected "
                          "the path of a Chromium or Chrome browser")
    for name in CHROMIUM_NAMES:
        path = shutil.which(name)
        if path:
            return path
    raise OutputError("a PDF needs Chromium to print the report, and none was found (looked "
                      f"for {', '.join(CHROMIUM_NAMES)} on the PATH): install it "
                      "(apt-get install chromium) or set GENEVAKIT_CHROMIUM to its path")


def write_pdf(html_path: str | os.PathLike[str], pdf_path: str | os.PathLike[str],
              chromium: str | None = None) -> Path:
    """Print an HTML file to an A4 PDF with headless Chromium, written atomically.

    Parameters
    ----------
    html_path : str or os.PathLike
        The report's HTML file.
    pdf_path : str or os.PathLike
        The PDF to write (replaced if it exists; left as it was if printing fails).
    chromium : str or None, optional
        The browser's executable (default None: :func:`find_chromium`).

    Returns
    -------
    pathlib.Path
        ``pdf_path``.

    Raises
    ------
    OutputError
        If no browser is found, or it fails, times out or writes no PDF.
    """
    exe = chromium or find_chromium()
    # an error inside the block is reported by atomic_path as "cannot write PDF: ..."
    url = Path(html_path).resolve().as_uri()
    with tempfile.TemporaryDirectory(prefix="genevakit-chromium-") as profile, \
            atomic_path(pdf_path) as tmp:
        cmd = [exe, *CHROMIUM_FLAGS, f"--user-data-dir={profile}",
               f"--print-to-pdf={tmp}", url]
        try:
            out = subprocess.run(cmd, capture_output=True, text=True, timeout=PRINT_TIMEOUT_S,
                                 stdin=subprocess.DEVNULL, check=False)
        except subprocess.TimeoutExpired as exc:
            raise OutputError(f"Chromium did not finish printing within "
                              f"{PRINT_TIMEOUT_S:.0f} s") from exc
        except OSError as exc:
            raise OutputError(f"cannot run {exe!r}: {exc}") from exc
        head = tmp.read_bytes()[:5] if tmp.exists() else b""
        if out.returncode != 0 or head != b"%PDF-":
            last = (out.stderr.strip().splitlines() or ["no message"])[-1]
            raise OutputError(f"Chromium exited with {out.returncode} and printed no PDF "
                              f"({last})")
    return Path(pdf_path)
