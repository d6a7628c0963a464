"""The audit of early verdicts against full trials.

The audited sweeps ran with ``sweep.early_stop=false``: every trial to its end, recording the
early verdict that would have ended it; they are compared trial by trial.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

from camctl.errors import OutputError
from camctl.sweep.trial_log import value_column


@dataclass(frozen=True, slots=True)
class AuditSummary:
    """Early against full verdicts over the audited trials.

    Attributes:
        trials: Trials audited.
        early: Trials with an early verdict.
        disagreements: Early verdicts that differ from the trial's full outcome.
        undecided: Trials whose full outcome is ``undecided``.
        early_fell: Early falls, and how many of them the full trial confirmed.
        early_survived: Early survivals, and how many of them the full trial confirmed.
        simulated_s: Simulated time of the full trials, from their push on (s).
        simulated_early_s: What the same trials simulate when ended at their early verdicts,
            from their push on (s).
    """

    trials: int
    early: int
    disagreements: int
    undecided: int
    early_fell: tuple[int, int]
    early_survived: tuple[int, int]
    simulated_s: float
    simulated_early_s: float


def audited_key(folder: Path) -> str:
    """The key a sweep folder searched, from its config.yaml.

    Raises:
        OutputError: No readable config.yaml, or one of a sweep whose trials stopped at their
            early verdicts (``sweep.early_stop`` true): they agree by construction.
    """
    path = folder / "config.yaml"
    try:
        cfg = yaml.safe_load(path.read_text().split("\n# axes\n")[0])
    except (OSError, UnicodeDecodeError, yaml.YAMLError) as exc:
        raise OutputError(f"{path}: cannot be read as a sweep's config.yaml ({exc})") from exc
    sweep = cfg.get("sweep") if isinstance(cfg, dict) else None
    if not isinstance(sweep, dict):
        raise OutputError(f"{path}: not a sweep's config.yaml (no sweep)")
    if sweep.get("early_stop", True) is not False:
        raise OutputError(
            f"{folder}: its trials stopped at their early verdicts; audit a sweep run with "
            "sweep.early_stop=false"
        )
    return str(sweep.get("key", "push.force_n"))


def read_audited(folders: list[Path]) -> pd.DataFrame:
    """The trials of audit sweep folders: ``sweep`` (the folder), ``key`` and ``value``.

    Raises:
        OutputError: A folder that is not an audit sweep's (``audited_key``), without a
            trials.csv, or from a version without verdicts.
    """
    frames = []
    for folder in folders:
        path = folder / "trials.csv"
        if not path.is_file():
            raise OutputError(f"{folder}: no trials.csv; not a sweep folder")
        key = audited_key(folder)
        # A trial without an early verdict has "" as its outcome and "nan" as its time.
        frame = pd.read_csv(path, keep_default_na=False, na_values=["", "nan"])
        if "early_outcome" not in frame.columns:
            raise OutputError(f"{path}: no early verdicts recorded (made before them)")
        frame = frame.rename(columns={value_column(key): "value"})
        frames.append(frame.assign(sweep=str(folder), key=key))
    return pd.concat(frames, ignore_index=True)


def summarize(trials: pd.DataFrame) -> AuditSummary:
    """Count the agreements of early and full verdicts (``read_audited``'s frame)."""
    early = trials["early_outcome"].fillna("")
    has_early = early != ""
    agree = has_early & (early == trials["outcome"])
    start_s = trials["push_start_s"]
    early_end_s = np.where(has_early, trials["early_time_s"], trials["simulated_s"])
    return AuditSummary(
        trials=len(trials),
        early=int(has_early.sum()),
        disagreements=int((has_early & ~agree).sum()),
        undecided=int((trials["outcome"] == "undecided").sum()),
        early_fell=(int((early == "fell").sum()), int((agree & (early == "fell")).sum())),
        early_survived=(
            int((early == "survived").sum()),
            int((agree & (early == "survived")).sum()),
        ),
        simulated_s=float((trials["simulated_s"] - start_s).sum()),
        simulated_early_s=float((early_end_s - start_s).sum()),
    )


def disagreements(trials: pd.DataFrame) -> pd.DataFrame:
    """The trials whose early verdict differs from their full outcome."""
    early = trials["early_outcome"].fillna("")
    return trials[(early != "") & (early != trials["outcome"])]


def audit_markdown(summary: AuditSummary, folders: list[Path], keys: list[str]) -> str:
    """audit.md: the counts, the cost saved, and the folders audited."""
    s = summary
    saved = 1.0 - s.simulated_early_s / s.simulated_s if s.simulated_s > 0 else float("nan")
    lines = [
        "# Early verdicts against full trials",
        "",
        f"{s.trials} trials of {len(folders)} sweeps, each run to its end "
        "(`sweep.early_stop=false`).",
        "",
        "| | trials | confirmed by the full trial |",
        "|---|---:|---:|",
        f"| early fall (past recovery) | {s.early_fell[0]} | {s.early_fell[1]} |",
        f"| early survival (back on the unpushed walk) | {s.early_survived[0]} | "
        f"{s.early_survived[1]} |",
        f"| no early verdict | {s.trials - s.early} | |",
        "",
        f"**Disagreements: {s.disagreements}.** Full outcomes `undecided`: {s.undecided}.",
        "",
        f"Simulated after the push: {s.simulated_s:.0f} s run to the end, "
        f"{s.simulated_early_s:.0f} s ended at the early verdicts ({100 * saved:.0f} % less).",
        "",
        f"Searched: {', '.join(keys)}. Folders: " + ", ".join(f"`{f}`" for f in folders) + ".",
    ]
    return "\n".join(lines) + "\n"


def write_audit(folders: list[Path], out: Path) -> AuditSummary:
    """Write audit.md and disagreements.csv (empty but for its header if none) into ``out``.

    Raises:
        OutputError: A folder that is not an audit sweep's (``read_audited``).
    """
    trials = read_audited(folders)
    summary = summarize(trials)
    out.mkdir(parents=True, exist_ok=True)
    keys = list(dict.fromkeys(trials["key"]))
    (out / "audit.md").write_text(audit_markdown(summary, folders, keys))
    columns = ["sweep", "cell", "key", "value", "outcome", "early_outcome", "early_time_s"]
    disagreements(trials)[columns].to_csv(out / "disagreements.csv", index=False)
    return summary
