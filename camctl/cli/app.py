"""The typer application, its consoles, the options several commands share, and their exits.

Nothing here imports MuJoCo, Pinocchio, pandas or matplotlib: ``camctl --help`` and a refused
override answer at once; each command imports what it needs when it runs.
"""

from __future__ import annotations

import contextlib
import errno
import functools
import os
import signal
import sys
import threading
import time
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from pathlib import Path
from typing import Annotated, Any, TypeVar

import typer
from rich.console import Console

from camctl.errors import CamctlError, ConfigError

app = typer.Typer(
    name="camctl",
    help=(
        "Humanoid push-recovery experiments on TOCABI: CP feedback walking with centroidal "
        "angular momentum control by QP or HQP (Kim et al., IROS 2022).\n\n"
        "Configuration is Hydra overrides, e.g. controller=stand push.force_n=350 "
        "robot.foot_scale=0.85; camctl config lists the groups and their options."
    ),
    no_args_is_help=True,
    add_completion=False,
    pretty_exceptions_enable=False,
    rich_markup_mode=None,  # plain help: no type metavars, no box wrapped at 80 columns
    context_settings={"max_content_width": 100, "terminal_width": 100},
)
err_console = Console(stderr=True, soft_wrap=True)  # one line per message, also in a log
# Tables at their full width in a log or a pipe (rich would cut them to 80 columns there).
console = Console(
    soft_wrap=True, width=160 if sys.stdout is None or not sys.stdout.isatty() else None
)

OverridesArg = Annotated[
    list[str] | None,
    typer.Argument(
        help="Hydra overrides: group=option (push=none) or key=value (push.force_n=350).",
        show_default=False,
    ),
]
QuietOption = Annotated[bool, typer.Option("--quiet", "-q", help="No progress.")]


class Terminated(BaseException):
    """SIGTERM, raised where the process is, so that it unwinds like Ctrl-C (and cleans up)."""


def _raise_terminated(signum: int, frame: object) -> None:
    raise Terminated


@contextmanager
def sigterm_raises() -> Iterator[None]:
    """SIGTERM raises ``Terminated`` while a command runs; the previous handler is restored.

    Only in the main thread (where Python delivers signals); an in-process caller or a test
    gets its own handler back when the command returns.
    """
    if threading.current_thread() is threading.main_thread():
        previous = signal.signal(signal.SIGTERM, _raise_terminated)
        try:
            yield
        finally:
            signal.signal(signal.SIGTERM, previous)
    else:
        yield


def fail(exc: CamctlError) -> typer.Exit:
    """Print a camctl error on one line; the exit with code 2 to raise."""
    err_console.print(f"camctl: error: {exc}", markup=False, highlight=False, soft_wrap=True)
    return typer.Exit(code=2)


def interrupted(what: str, exc: BaseException) -> typer.Exit:
    """The exit of a command stopped by Ctrl-C (130) or SIGTERM (143), with one line."""
    err_console.print(f"camctl: {what}", highlight=False, markup=False)
    return typer.Exit(code=143 if isinstance(exc, Terminated) else 130)


OUTPUT_ERRNOS = (errno.EPIPE, errno.ENOSPC, errno.EBADF, errno.EIO, errno.EDQUOT)
"""Why writing standard output fails: a closed pipe, a full disk or quota, a closed file."""


def main() -> None:
    """The ``camctl`` entry point: the app, and one line when standard output cannot be written.

    Click lets a full device (``>/dev/full``) end in a traceback, while it prints the help or
    at the interpreter's last flush; here that, and a closed standard output (``>&-``), is one
    line on stderr and exit code 2. A pipe closed by its reader (``| head``) stays Click's: a
    silent exit 1, as other command-line tools end there.
    """
    if sys.stdout is None:  # started with standard output closed (>&-)
        print("camctl: error: standard output is closed", file=sys.stderr)
        raise SystemExit(2)
    try:
        try:
            app()
        finally:
            sys.stdout.flush()
    except OSError as exc:
        if exc.errno not in OUTPUT_ERRNOS:
            raise
        _mute_stdout()
        reason = os.strerror(exc.errno) if exc.errno else str(exc)
        with contextlib.suppress(OSError):
            print(f"camctl: error: cannot write the output: {reason}", file=sys.stderr)
        raise SystemExit(2) from None


def _mute_stdout() -> None:
    """Point standard output at /dev/null, so that the interpreter's last flush cannot fail."""
    with contextlib.suppress(OSError, ValueError):
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())


F = TypeVar("F", bound=Callable[..., Any])


def command(func: F) -> F:
    """Register a command that SIGTERM stops like Ctrl-C, with a one-line exit for the rest.

    The command's own handlers say what was kept; anything else that stops it (Ctrl-C,
    SIGTERM, a camctl error, a working directory that no longer exists) ends with one line
    and its exit code, never a traceback (standard output that cannot be written: ``main``).
    """

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        name = func.__name__.rstrip("_").replace("_", "-")
        try:
            with sigterm_raises():
                _require_working_directory()
                return func(*args, **kwargs)
        except (KeyboardInterrupt, Terminated) as exc:
            raise interrupted(f"{name} interrupted", exc) from None
        except CamctlError as exc:
            raise fail(exc) from None

    app.command(name=func.__name__.rstrip("_").replace("_", "-"))(wrapper)
    return func


def _require_working_directory() -> None:
    """Refuse to start in a working directory that was deleted (every output path is under it).

    Raises:
        ConfigError: The working directory does not exist.
    """
    try:
        os.getcwd()
    except FileNotFoundError:
        raise ConfigError(
            "working directory", "no longer exists; cd to an existing folder"
        ) from None


def timestamped_output(prefix: str, suffix: str = "") -> Path:
    """outputs/<prefix>-<local time as YYYYmmdd-HHMMSS><suffix>: a command's default output."""
    return Path("outputs") / f"{prefix}-{time.strftime('%Y%m%d-%H%M%S')}{suffix}"


def _one_out(values: list[Path] | None) -> list[Path] | None:
    """Refuse ``--out`` given twice (the last would silently win), or as '' or '.'.

    Typer would read '' as the current folder.
    """
    if values and len(values) > 1:
        raise fail(ConfigError("--out", f"given {len(values)} times; give it once"))
    if values and str(values[0]) in ("", "."):
        raise fail(ConfigError("--out", "is empty or '.'; give the folder to write"))
    return values


def out_option(help_text: str) -> Any:
    """A command's ``--out``: one path, refused if given twice, '' or '.' (``_one_out``)."""
    return typer.Option("--out", metavar="PATH", callback=_one_out, help=help_text)


@app.callback()
def _callback() -> None:
    """camctl: humanoid push-recovery experiments: run, sweep, report, bench."""
