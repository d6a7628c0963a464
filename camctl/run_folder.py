"""Write a run folder atomically: everything goes to a hidden temporary folder first."""

from __future__ import annotations

import contextlib
import json
import os
import platform
import shutil
import socket
import subprocess
import time
from collections.abc import Iterator
from contextlib import contextmanager
from datetime import datetime
from importlib import metadata
from pathlib import Path

from camctl.errors import OutputError

PACKAGES = ("camctl", "mujoco", "pin", "qpsolvers", "numpy", "scipy", "hydra-core", "pandas")


def default_run_dir(controller: str, root: Path = Path("outputs")) -> Path:
    """``outputs/run-<date>-<time>-<controller>``, unique within the second."""
    stamp = datetime.now().strftime("%Y%m%d-%H%M%S")
    path = root / f"run-{stamp}-{controller}"
    n = 1
    while path.exists():
        n += 1
        path = root / f"run-{stamp}-{controller}-{n}"
    return path


def _alive(pid: int) -> bool:
    """Whether a process of this id exists."""
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def _remove_stale_stagings(final: Path) -> None:
    """Delete staging folders of ``final`` left by runs that were killed (their process is gone)."""
    for stale in final.parent.glob(f".{final.name}.partial-*"):
        pid = stale.name.rsplit("-", 1)[-1]
        if pid.isdigit() and not _alive(int(pid)):
            shutil.rmtree(stale, ignore_errors=True)


def _make_parents(folder: Path, created: list[Path]) -> None:
    """Create folder and its missing parents, recording each created one (deepest first)."""
    for path in reversed([p for p in [folder, *folder.parents] if not p.exists()]):
        path.mkdir()
        created.insert(0, path)


def _remove(staging: Path, created: list[Path]) -> None:
    """Remove the staging folder and the (empty) parents created for it."""
    shutil.rmtree(staging, ignore_errors=True)
    for parent in created:
        with contextlib.suppress(OSError):
            parent.rmdir()


@contextmanager
def staged_dir(final: Path) -> Iterator[Path]:
    """Yield a temporary folder beside ``final``; rename it to ``final`` only on success.

    On any failure, including SIGINT and (where the CLI turns it into an exception) SIGTERM,
    the staging folder and the parents this created are removed; staging folders of earlier
    runs that were killed outright (SIGKILL) are removed on the next run into the same place.

    Raises:
        OutputError: ``final`` exists and is not empty, or cannot be created.
    """
    try:
        taken = final.exists() and (not final.is_dir() or any(final.iterdir()))
    except OSError as exc:  # a name too long, a folder that cannot be read
        raise OutputError(f"--out {final}: cannot create it ({exc.strerror})") from exc
    if taken:
        what = "exists and is not empty" if final.is_dir() else "is not a folder"
        raise OutputError(f"--out {final}: {what}; choose a new folder")
    staging = final.parent / f".{final.name}.partial-{os.getpid()}"
    created: list[Path] = []
    try:
        _make_parents(final.parent, created)
        _remove_stale_stagings(final)
        shutil.rmtree(staging, ignore_errors=True)
        staging.mkdir()
    except OSError as exc:
        _remove(staging, created)
        raise OutputError(f"--out {final}: cannot create it ({exc.strerror})") from exc
    try:
        yield staging
        if final.exists():
            final.rmdir()
        staging.rename(final)
    except OSError as exc:
        _remove(staging, created)
        raise OutputError(f"--out {final}: cannot write it ({exc.strerror})") from exc
    except BaseException:
        _remove(staging, created)
        raise


def _git_sha() -> str:
    try:
        out = subprocess.run(
            ["git", "rev-parse", "HEAD"],
            capture_output=True,
            text=True,
            timeout=5,
            cwd=Path(__file__).resolve().parent,
            check=False,
        )
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return out.stdout.strip() or "unknown"


def run_meta(timings: dict[str, float]) -> dict[str, object]:
    """Versions, git SHA, host and timings of a run, for ``meta.json``."""
    versions = {}
    for name in PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return {
        "created": datetime.now().astimezone().isoformat(timespec="seconds"),
        "git_sha": _git_sha(),
        "versions": versions,
        "host": {
            "hostname": socket.gethostname(),
            "platform": platform.platform(),
            "python": platform.python_version(),
            "cpu_count": os.cpu_count(),
        },
        "timings_s": timings,
        "unix_time": time.time(),
    }


def write_json(path: Path, payload: dict[str, object]) -> None:
    """Write JSON with stable formatting."""
    path.write_text(json.dumps(payload, indent=2, default=str) + "\n")
