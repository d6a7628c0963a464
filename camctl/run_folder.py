"""Write a run folder atomically: everything goes to a hidden temporary folder first."""

from __future__ import annotations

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


@contextmanager
def staged_dir(final: Path) -> Iterator[Path]:
    """Yield a temporary folder beside ``final``; rename it to ``final`` only on success.

    Raises:
        OutputError: ``final`` exists and is not empty, or cannot be created.
    """
    if final.exists() and (not final.is_dir() or any(final.iterdir())):
        raise OutputError(f"--out {final}: exists and is not empty; choose a new folder")
    try:
        final.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise OutputError(f"--out {final}: cannot create it ({exc.strerror})") from exc
    staging = final.parent / f".{final.name}.partial-{os.getpid()}"
    shutil.rmtree(staging, ignore_errors=True)
    staging.mkdir()
    try:
        yield staging
    except BaseException:
        shutil.rmtree(staging, ignore_errors=True)
        raise
    if final.exists():
        final.rmdir()
    staging.rename(final)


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
