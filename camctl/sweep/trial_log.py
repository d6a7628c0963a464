"""trials.csv: one row per finished trial, append-only, so a killed sweep resumes.

Each row is written with a single ``os.write`` of one whole line on a file opened for appending,
then fsync'ed: a sweep killed at any moment loses at most the trials in flight. A last line cut
short (power loss, a full disk) is cut off before the next append, so the next row starts on a
line of its own, and it is never read: only whole lines (ending in a newline) with as many
fields as the header and a valid search value, round and outcome are rows.
"""

from __future__ import annotations

import csv
import io
import math
import os
from collections.abc import Mapping, Sequence
from pathlib import Path

from camctl.errors import OutputError
from camctl.metrics import Metric, TrialMetrics, UnknownMetricError, check_metric_names
from camctl.verdict.outcome import Outcome

STEP_METRICS = (
    "steps_adjusted",
    "step_move_max_m",
    "steps_at_length_bound",
    "steps_at_width_bound",
    "steps_at_shortest",
)
"""A stepping controller's metrics that a sweep keeps, also either side of each threshold."""
KEPT_METRICS = check_metric_names(
    (
        "survived",
        "outcome",
        "early_outcome",
        "early_time_s",
        "simulated_s",
        "fall_time_s",
        "fall_reason",
        "peak_cp_error_m",
        "min_cp_x_m",
        "peak_cam_cmd_y_nms",
        "peak_cam_des_y_nms",
        "peak_cam_y_nms",
        "peak_cam_cmd_x_nms",
        "peak_cam_cmd_xy_nms",
        "rms_cam_error_nms",
        "cam_cmd_y_integral_nms2",
        "j_eq_x_ns",
        "soft_limit_time_Waist2_s",
        "qp_failures",
        *STEP_METRICS,
        "push_start_s",
        "push_impulse_ns",
        "wall_time_s",
    ),
    TrialMetrics.column_names(),
    "KEPT_METRICS",
)
"""The metrics of a trial a sweep keeps (checked against ``TrialMetrics``'s columns)."""
AT_MAX_SURVIVED = check_metric_names(
    (
        "push_impulse_ns",
        "peak_cam_cmd_y_nms",
        "peak_cam_des_y_nms",
        "peak_cam_y_nms",
        "peak_cam_cmd_x_nms",
        "peak_cam_cmd_xy_nms",
        "cam_cmd_y_integral_nms2",
        "j_eq_x_ns",
        "soft_limit_time_Waist2_s",
        *STEP_METRICS,
    ),
    KEPT_METRICS,
    "AT_MAX_SURVIVED",
)
"""Metrics table.csv gives for each cell's largest survived value (numbers)."""
AT_MIN_FALLEN = check_metric_names(
    ("fall_reason", "fall_time_s", *STEP_METRICS),
    KEPT_METRICS,
    "AT_MIN_FALLEN",
)
"""Metrics table.csv gives, suffixed ``_at_min_fallen``, for each cell's smallest fallen value."""
TEXT_METRICS = check_metric_names(
    ("outcome", "early_outcome", "fall_reason"), KEPT_METRICS, "TEXT_METRICS"
)
"""Kept metrics that are text; the others are read back as numbers."""

OUTCOMES = frozenset(str(o) for o in Outcome)
"""The outcomes a row may hold."""
_TAIL_BYTES = 4096
"""How much of the file's end is read at a time to find its last newline."""


def _number(text: str) -> float:
    """A logged metric as a float; NaN for an empty field."""
    try:
        return float(text)
    except ValueError:
        return math.nan


def value_column(key: str) -> str:
    """The column of the searched key's value in trials.csv: its last part (``force_n``)."""
    return key.rsplit(".", 1)[-1]


def _complete_length(fd: int) -> int:
    """The length of an open file up to and including its last newline (bytes); 0 if none."""
    end = os.fstat(fd).st_size
    while end > 0:
        start = max(0, end - _TAIL_BYTES)
        newline = os.pread(fd, end - start, start).rfind(b"\n")
        if newline >= 0:
            return start + newline + 1
        end = start
    return 0


def _is_row(row: dict[str, str], value_column: str) -> bool:
    """Whether the fields of a whole line hold a trial: a value, a round, probes, an outcome.

    A line glued onto a cut one has its fields shifted: it fails this or the field count.
    """
    try:
        float(row[value_column])
        int(row["round"]), int(row["probes"])
        _ = row["guess"] == "" or float(row["guess"])
    except ValueError:
        return False
    return row["survived"] in ("True", "False") and row["outcome"] in OUTCOMES


class TrialLog:
    """The trials of a sweep folder: what is done, and appending what finishes.

    Args:
        path: ``trials.csv`` in the sweep folder (created with a header if missing).
        key: The searched config key; its value is the second column.

    Raises:
        OutputError: The file's header is not the columns this version writes.
    """

    def __init__(self, path: Path, key: str = "push.force_n") -> None:
        self.path = path
        self.columns = ("cell", value_column(key), "round", "probes", "guess", *KEPT_METRICS)
        self._probes: dict[tuple[str, int], int] = {}  # (cell, round) -> probes
        self._guesses: dict[str, float | None] = {}  # cell -> where its search started
        self.rows: dict[tuple[str, float], dict[str, str]] = {}
        lines = self._complete_lines()
        if not lines:  # a new file, or one cut before its header was whole
            self._write_line(self.columns)
            return
        if tuple(next(csv.reader([lines[0]]))) != self.columns:
            raise OutputError(
                f"{path}: its columns are not those of this camctl's trials.csv "
                f"({', '.join(self.columns)}); choose a new folder"
            )
        for line in lines[1:]:
            fields = next(csv.reader([line]), [])
            if len(fields) == len(self.columns):
                row = dict(zip(self.columns, fields, strict=True))
                if _is_row(row, self.columns[1]):
                    self._keep(row)

    def _complete_lines(self) -> list[str]:
        """The file's whole lines (each ended by a newline), without their newlines.

        A line that is not UTF-8 (a damaged block) becomes an empty line: no row.
        """
        if not self.path.is_file():
            return []
        data = self.path.read_bytes()
        return [_decoded(line) for line in data[: data.rfind(b"\n") + 1].split(b"\n")[:-1]]

    def _keep(self, row: dict[str, str]) -> None:
        """Take in one row as read or appended."""
        self.rows[(row["cell"], float(row[self.columns[1]]))] = row
        self._probes[(row["cell"], int(row["round"]))] = int(row["probes"])
        guess = _number(row["guess"])
        self._guesses.setdefault(row["cell"], guess if math.isfinite(guess) else None)

    def _write_line(self, values: Sequence[object]) -> None:
        """Append one CSV line with one ``os.write``, after cutting off a partial last line."""
        buffer = io.StringIO()
        csv.writer(buffer, lineterminator="\n").writerow(values)
        fd = os.open(self.path, os.O_RDWR | os.O_APPEND | os.O_CREAT, 0o644)
        try:
            whole = _complete_length(fd)
            if whole < os.fstat(fd).st_size:
                os.ftruncate(fd, whole)
            os.write(fd, buffer.getvalue().encode())
            os.fsync(fd)
        finally:
            os.close(fd)

    def threshold_metrics(
        self, cell: str, max_survived: float, min_fallen: float
    ) -> dict[str, float | str]:
        """The metrics either side of a cell's threshold.

        Returns:
            ``AT_MAX_SURVIVED`` of the trial at max_survived and ``AT_MIN_FALLEN`` (suffixed
            ``_at_min_fallen``) of the one at min_fallen; NaN (or "") where a trial is not
            logged or the metric is empty.
        """
        survived = self.rows.get((cell, float(max_survived)), {})
        fallen = self.rows.get((cell, float(min_fallen)), {})
        out: dict[str, float | str] = {k: _number(survived.get(k, "")) for k in AT_MAX_SURVIVED}
        for k in AT_MIN_FALLEN:
            text = fallen.get(k, "")
            out[f"{k}_at_min_fallen"] = text if k in TEXT_METRICS else _number(text)
        return out

    def outcome(self, cell: str, value: float) -> Outcome | None:
        """How this trial ended, or None if it has not been run."""
        row = self.rows.get((cell, float(value)))
        return None if row is None else Outcome(row["outcome"])

    def simulated_s(self, cell: str, from_push: bool) -> float:
        """The simulated time of a cell's logged trials (s), from their push onsets if asked.

        A branched trial starts at its push onset: only the time after it was simulated for it.
        """
        total = 0.0
        for (name, _), row in self.rows.items():
            if name == cell:
                start_s = _number(row["push_start_s"]) if from_push else 0.0
                total += _number(row["simulated_s"]) - start_s
        return total

    def has_cell(self, cell: str) -> bool:
        """Whether any trial of the cell is logged."""
        return cell in self._guesses

    def guess_of(self, cell: str) -> float | None:
        """Where the cell's search started (``CellQueue``), as its first logged trial says."""
        return self._guesses.get(cell)

    def probes_of_round(self, cell: str, round_index: int) -> int | None:
        """How many probes a cell's round had, or None if none of its trials is logged."""
        return self._probes.get((cell, round_index))

    def append(
        self,
        cell: str,
        value: float,
        metrics: Mapping[str, Metric | None],
        round_index: int = -1,
        probes: int = 1,
        guess: float | None = None,
    ) -> None:
        """Record a finished trial (at most once per cell and value), with its search round.

        Args:
            cell: The cell's name.
            value: The searched key's value.
            metrics: Every one of ``KEPT_METRICS`` (``TrialMetrics.pick``), None for one of
                a group the trial does not have.
            round_index: The search round of the trial.
            probes: The number of probes of that round.
            guess: Where the cell's search started, None for the bounds alone.

        Raises:
            UnknownMetricError: A kept metric that ``metrics`` lacks.
        """
        if (cell, float(value)) in self.rows:
            return
        missing = [k for k in KEPT_METRICS if k not in metrics]
        if missing:
            raise UnknownMetricError(f"trials.csv: metric '{missing[0]}' not given")
        values: list[object] = [cell, float(value), round_index, probes, guess]
        values += [metrics[k] for k in KEPT_METRICS]
        self._write_line(values)
        # As csv writes them (None as an empty field), so a resumed sweep reads the same.
        self._keep(
            {c: "" if v is None else str(v) for c, v in zip(self.columns, values, strict=True)}
        )


def fall_after_push_s(log: TrialLog, cell: str, value: float) -> float:
    """A logged trial's fall time from its push onset (s); NaN if it did not fall."""
    row = log.rows[(cell, float(value))]
    return _number(row["fall_time_s"]) - _number(row["push_start_s"])


def _decoded(line: bytes) -> str:
    """A line of trials.csv as text; "" (no row) for one that is not UTF-8."""
    try:
        return line.decode()
    except UnicodeDecodeError:
        return ""
