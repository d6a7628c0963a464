"""Progress of a command on stderr: a bar on a terminal, a plain line every few seconds in a log.

Redrawn only when the caller reports progress (between ticks, or when a trial finishes), never
from a thread of its own.
"""

from __future__ import annotations

import time
from types import TracebackType

from rich.console import Console
from rich.progress import BarColumn, Progress, TextColumn, TimeRemainingColumn

PLAIN_EVERY_S = 5.0
"""Seconds between two plain progress lines when stderr is not a terminal."""


class ProgressDisplay:
    """Progress of one task towards ``total`` units.

    Args:
        console: Where to draw (stderr).
        name: What progresses (``trial``, ``sweep``).
        total: The amount at completion.
        unit: What ``total`` counts (``%`` shows a fraction as a percentage).
        quiet: Show nothing.
    """

    def __init__(self, console: Console, name: str, total: float, unit: str, quiet: bool) -> None:
        self.console, self.name, self.total, self.unit = console, name, total, unit
        self.quiet = quiet
        self._bar: Progress | None = None
        self._last_s = time.monotonic()

    def __enter__(self) -> ProgressDisplay:
        if not self.quiet and self.console.is_terminal:
            done = (
                "{task.percentage:>3.0f}%"
                if self.unit == "%"
                else f"{{task.completed:.0f}}/{{task.total:.0f}} {self.unit}"
            )
            self._bar = Progress(
                TextColumn(f"[bold]{self.name}[/] {{task.description}}"),
                BarColumn(),
                TextColumn(done),
                TimeRemainingColumn(),
                console=self.console,
                transient=True,
                auto_refresh=False,
            )
            self._bar.__enter__()
            self._task = self._bar.add_task("", total=self.total)
            self._bar.refresh()
        return self

    def update(self, completed: float, description: str = "") -> None:
        """Report progress: redraw the bar, or print a plain line if the last is old enough."""
        if self._bar is not None:
            self._bar.update(self._task, completed=completed, description=description, refresh=True)
        elif not self.quiet and time.monotonic() - self._last_s >= PLAIN_EVERY_S:
            self._last_s = time.monotonic()
            done = (
                f"{100 * completed / self.total:.0f} %"
                if self.unit == "%"
                else f"{completed:.0f}/{self.total:.0f} {self.unit}"
            )
            extra = f", {description}" if description else ""
            self.console.print(f"{self.name}: {done}{extra}", highlight=False, soft_wrap=True)

    def __exit__(
        self,
        kind: type[BaseException] | None,
        error: BaseException | None,
        trace: TracebackType | None,
    ) -> None:
        if self._bar is not None:
            self._bar.__exit__(kind, error, trace)
