"""Write a run folder atomically: everything goes to a hidden temporary folder first."""

from __future__ import annotations

import contextlib
import errno
import json
import os
import platform
import shutil
import socket
import subprocess
import tempfile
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


def _writable_ancestor(path: Path) -> None:
    """Raise unless a file can be created in the nearest existing folder above ``path``.

    Tried with a temporary file that is removed at once: permission bits say nothing to root,
    and /proc refuses what its bits allow.

    Raises:
        OSError: No folder above it accepts a file.
    """
    existing = next(p for p in [path.parent, *path.parent.parents] if p.exists())
    if not existing.is_dir():
        raise NotADirectoryError(errno.ENOTDIR, "not a folder", str(existing))
    with tempfile.TemporaryFile(dir=existing):
        pass


def check_output(path: Path, kind: str) -> None:
    """Refuse an output path that cannot be written, before any work is done.

    Args:
        path: The ``--out`` given.
        kind: ``file`` (an existing file is replaced) or ``folder`` (an existing folder is
            written into).

    Raises:
        OutputError: A symbolic link that leads nowhere, a path of the other kind, a name too
            long, or no folder above it that accepts a file.
    """
    try:
        if path.is_symlink() and not path.exists():
            raise OutputError(
                f"--out {path}: is a symbolic link to {os.readlink(path)}, which does not exist"
            )
        other = path.is_dir() if kind == "file" else path.exists() and not path.is_dir()
        if other:
            raise OutputError(f"--out {path}: is not a {kind}; give a {kind}")
        if not path.exists():
            _writable_ancestor(path)
    except OSError as exc:
        reason = exc.strerror or str(exc)
        raise OutputError(f"--out {path}: cannot write it ({reason})") from exc


def check_new_folder(final: Path) -> None:
    """Refuse an output folder that exists with files in it, or cannot be a folder.

    Raises:
        OutputError: ``final`` exists and is not empty or not a folder, is a symbolic link,
            or its name cannot be created (too long, a parent that cannot be read).
    """
    try:
        if final.is_symlink():
            raise OutputError(
                f"--out {final}: is a symbolic link (to {os.readlink(final)}); give a folder"
            )
        taken = final.exists() and (not final.is_dir() or any(final.iterdir()))
    except OSError as exc:  # a name too long, a folder that cannot be read
        raise OutputError(f"--out {final}: cannot create it ({exc.strerror})") from exc
    if taken:
        what = "exists and is not empty" if final.is_dir() else "is not a folder"
        raise OutputError(f"--out {final}: {what}; choose a new folder")


@contextmanager
def staged_dir(final: Path) -> Iterator[Path]:
    """Yield a temporary folder beside ``final``; rename it to ``final`` only on success.

    On any failure, including SIGINT and (where the CLI turns it into an exception) SIGTERM,
    the staging folder and the parents this created are removed; staging folders of earlier
    runs that were killed outright (SIGKILL) are removed on the next run into the same place.

    Raises:
        OutputError: ``final`` exists and is not empty, or cannot be created.
    """
    check_new_folder(final)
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


def git_dirty(folder: Path) -> bool | None:
    """Whether the files under ``folder`` differ from the commit (edited or new); None: no git.

    With ``git_sha``, whether that commit is the code that ran: a study run from an edited tree
    says so in its meta.json.
    """
    try:
        out = subprocess.run(
            ["git", "status", "--porcelain", "--", "."],
            capture_output=True,
            text=True,
            timeout=5,
            cwd=folder,
            check=False,
        )
    except (OSError, subprocess.SubprocessError):
        return None
    return bool(out.stdout.strip()) if out.returncode == 0 else None


def run_meta(timings: dict[str, float]) -> dict[str, object]:
    """Versions, git SHA and ``git_dirty`` of the package, host and timings: ``meta.json``."""
    versions = {}
    for name in PACKAGES:
        try:
            versions[name] = metadata.version(name)
        except metadata.PackageNotFoundError:
            versions[name] = "not installed"
    return {
        "created": datetime.now().astimezone().isoformat(timespec="seconds"),
        "git_sha": _git_sha(),
        "git_dirty": git_dirty(Path(__file__).resolve().parent),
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
