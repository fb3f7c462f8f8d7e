"""The one progress bar (genevakit.progress, tqdm): terminal only, quiet on a closed pipe, a
final line that stays."""

from __future__ import annotations

import io

import pytest

from genevakit.progress import Progress


class Terminal(io.StringIO):
    """A stream that says it is a terminal."""

    def isatty(self) -> bool:
        return True


class HungUp(Terminal):
    """A terminal whose reader went away: every write fails as a closed pipe does."""

    writes = 0

    def write(self, s: str) -> int:
        self.writes += 1
        raise BrokenPipeError(32, "Broken pipe")


def _lines(text: str) -> list[str]:
    return [x for x in text.replace("\n", "\r").split("\r") if x.strip()]


def test_fractions_end_in_a_final_line() -> None:
    t = Terminal()
    p = Progress("simulate combined", stream=t, delay=0, every=0)
    for i in range(5):
        p(i / 4)
    assert t.getvalue().endswith("\n")  # 1.0 closed the bar: its line ended
    last = _lines(t.getvalue())[-1]
    bar = last.split("|")[1]  # the bar full: 24 fill characters, no space left
    assert last.startswith("simulate combined: 100%|") and len(bar) == 24 and " " not in bar
    n = len(t.getvalue())
    p(1.0)  # a repeated end prints nothing more
    assert len(t.getvalue()) == n


def test_a_message_is_shown_after_the_bar() -> None:
    t = Terminal()
    p = Progress("report", stream=t, delay=0, every=0)
    p(0.35, "sizing")
    p(1.0, "report ready")
    shown = _lines(t.getvalue())
    assert any("35%" in x and ", sizing]" in x for x in shown)
    assert "100%" in shown[-1] and ", report ready]" in shown[-1]


def test_a_short_run_shows_nothing() -> None:
    t = Terminal()
    p = Progress("engagement study", stream=t)  # the default delay: 1 s
    for i in range(5):
        p(i / 4)
    assert t.getvalue() == ""


def test_not_a_terminal_shows_nothing() -> None:
    for stream in (io.StringIO(), None):
        p = Progress("x", 3, unit="eval", phases=None, stream=stream, delay=0, show=True)
        if stream is None:  # pytest's captured stderr is no terminal either
            assert not p.shown
        p.update(3)
        p.close()
        assert p.done == 3
    s = io.StringIO()
    Progress("x", stream=s, delay=0)(1.0)
    assert s.getvalue() == ""


def test_closed_pipe_is_quiet() -> None:
    h = HungUp()
    with Progress("genevakit cad", phases=["outline", "DXF"], stream=h) as p:
        p.phase("outline")
        p.phase("DXF")
    assert h.writes == 1  # the first write failed, none was tried after it
    q = Progress("study", 4, unit="eval", stream=HungUp(), delay=0, every=0)
    for _ in range(4):
        q.update()
    q.close()
    assert q.done == 4


def test_phases_named_and_an_interrupted_run_stops_where_it_was() -> None:
    t = Terminal()
    with pytest.raises(KeyboardInterrupt), \
            Progress("genevakit cad", phases=["outline", "checks", "DXF"], stream=t) as p:
        p.phase("outline")
        p.phase("checks")
        raise KeyboardInterrupt
    last = _lines(t.getvalue())[-1]
    assert "1/3" in last and ", stopped]" in last and t.getvalue().endswith("\n")
    t = Terminal()
    with Progress("genevakit cad", phases=["outline", "checks"], stream=t) as p:
        p.phase("outline")
        p.phase("checks")
    shown = _lines(t.getvalue())
    assert [x for x in shown if ", outline]" in x] and [x for x in shown if ", checks]" in x]
    assert "2/2" in shown[-1] and ", done]" in shown[-1]
