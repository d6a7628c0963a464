"""A sweep folder's meta.json: each attempt's status, versions and timings, the earlier ones kept.

``status`` is ``running`` from the moment the folder is claimed, then ``finished``,
``interrupted`` (Ctrl-C, SIGTERM; or found still running by the next attempt: killed) or
``failed`` (an error).
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

from camctl.errors import OutputError
from camctl.run_folder import run_meta, write_json


def read_meta(path: Path) -> dict[str, Any]:
    """A sweep folder's meta.json ({} if there is none).

    Raises:
        OutputError: It cannot be read, or is not a sweep's (a JSON object whose
            ``earlier_runs``, if any, is a list).
    """
    if not path.exists():
        return {}
    try:
        meta = json.loads(path.read_text())
    except (OSError, UnicodeDecodeError, ValueError) as exc:
        raise OutputError(
            f"--out {path.parent}: its meta.json cannot be read as JSON ({exc}); "
            "choose a new folder"
        ) from exc
    if not isinstance(meta, dict) or not isinstance(meta.get("earlier_runs", []), list):
        raise OutputError(
            f"--out {path.parent}: its meta.json is not a sweep's; choose a new folder"
        )
    return meta


def meta_started(path: Path, study: dict[str, object], previous: dict[str, Any]) -> None:
    """meta.json of a sweep attempt that starts: ``status: running``, the earlier attempts kept.

    ``previous`` is the folder's meta.json before ({} for none). An earlier attempt still
    marked running was killed; it is kept as ``interrupted``. ``study`` (the overrides and axes
    the sweep was run with) is written at the top level.
    """
    earlier: list[object] = []
    if previous:
        previous = dict(previous)
        earlier = previous.pop("earlier_runs", [])
        if previous.get("status") == "running":
            previous["status"] = "interrupted"
        earlier.append(previous)
    write_json(path, {**run_meta({}), **study, "status": "running", "earlier_runs": earlier})


def meta_ended(path: Path, status: str) -> None:
    """Mark a sweep attempt that stopped as ``interrupted`` (Ctrl-C, SIGTERM) or ``failed``."""
    meta = read_meta(path)
    if meta.get("status") == "running":
        write_json(path, {**meta, "status": status})


def meta_finished(path: Path, total_s: float, resumed: bool, study: dict[str, object]) -> None:
    """meta.json of a sweep attempt that finished, after its earlier attempts."""
    current = read_meta(path)
    meta = run_meta({"total": total_s})
    meta.update(study)
    meta["resumed"] = resumed
    meta["status"] = "finished"
    meta["earlier_runs"] = current.get("earlier_runs", [])
    write_json(path, meta)
