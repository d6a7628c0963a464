"""trials.csv: a last line torn at any byte loses no other trial and glues nothing to the next."""

import csv
import math

import pytest

from camctl.errors import OutputError
from camctl.metrics import UnknownMetricError
from camctl.sweep.trial_log import KEPT_METRICS, TrialLog
from camctl.verdict.outcome import Outcome

CELLS = ["controller=hqp_cam,robot.foot_scale=0.7", "robot.foot_scale=1.0"]


def _metrics(survived: bool, peak_cp_error_m: float) -> dict:
    """A kept row: an outcome, a number, a text, and metrics of groups the trial lacks."""
    return {
        **dict.fromkeys(KEPT_METRICS),
        "survived": survived,
        "outcome": "survived" if survived else "fell",
        "fall_time_s": math.nan if survived else 8.25,
        "fall_reason": "" if survived else "trunk_tilt",
        "peak_cp_error_m": peak_cp_error_m,
    }


TRIALS = [(300.0, True, 0.1), (350.0, False, 0.25), (325.0, True, 0.125)]
"""(force_n, survived, peak_cp_error_m) of the logged trials, the last one torn."""
NEW = (337.0, False, 0.5)
"""The trial appended after the tear."""


def _written(path, cell):
    """trials.csv with TRIALS, and the offset at which its last line starts."""
    log = TrialLog(path)
    for round_index, (force, survived, err) in enumerate(TRIALS):
        log.append(cell, force, _metrics(survived, err), round_index, 1)
    data = path.read_bytes()
    return data, data.rstrip(b"\n").rfind(b"\n") + 1


def _assert_rows(log, cell, expected):
    """The cell's rows are exactly these (force, survived, peak_cp_error_m), field for field."""
    assert {k for k in log.rows if k[0] == cell} == {(cell, f) for f, _, _ in expected}
    for force, survived, err in expected:
        row = log.rows[(cell, force)]
        assert (log.outcome(cell, force) is Outcome.SURVIVED) is survived
        assert float(row["peak_cp_error_m"]) == err
        assert row["fall_reason"] == ("" if survived else "trunk_tilt")
        assert row["peak_cam_cmd_y_nms"] == ""


@pytest.mark.parametrize("cell", CELLS)
def test_a_last_line_torn_at_any_byte_is_cut_before_the_next_append(tmp_path, cell):
    path = tmp_path / "trials.csv"
    data, last = _written(path, cell)
    for end in range(last, len(data) + 1):  # the whole last line, then none of it, and between
        path.write_bytes(data[:end])
        whole = TRIALS if end == len(data) else TRIALS[:-1]  # without its newline it is torn
        log = TrialLog(path)
        _assert_rows(log, cell, whole)
        log.append(cell, NEW[0], _metrics(*NEW[1:]), 3, 1)
        again = TrialLog(path)
        _assert_rows(again, cell, [*whole, NEW])
        assert len(again.rows) == len(whole) + 1
        lines = path.read_text().split("\n")
        assert lines[-1] == ""  # ends with a newline
        assert len(lines) - 1 == 1 + len(whole) + 1  # header, the whole rows, the new one
        assert all(len(fields) == len(log.columns) for fields in csv.reader(lines[:-1]))


@pytest.mark.parametrize("cell", CELLS)
def test_a_line_glued_onto_a_torn_one_is_never_read_as_a_row(tmp_path, cell):
    """As an append that did not cut the torn line first left it (a folder of an earlier
    camctl): both trials are run again. Glued past the torn line's first field, the line has
    too many fields; glued inside it, its cell is one that no grid has."""
    path = tmp_path / "trials.csv"
    data, last = _written(path, cell)
    TrialLog(tmp_path / "new.csv").append(cell, NEW[0], _metrics(*NEW[1:]), 3, 1)
    new_line = (tmp_path / "new.csv").read_bytes().split(b"\n")[1] + b"\n"
    first_field = len(cell) + (2 if "," in cell else 0)  # bytes of the cell, quoted if need be
    for end in range(last + 1, len(data)):
        path.write_bytes(data[:end] + new_line)
        log = TrialLog(path)
        _assert_rows(log, cell, TRIALS[:-1])
        if end > last + first_field:
            assert len(log.rows) == len(TRIALS) - 1


def test_a_file_torn_inside_its_header_is_started_again(tmp_path):
    path = tmp_path / "trials.csv"
    TrialLog(path)
    header = path.read_bytes()
    for end in range(len(header)):
        path.write_bytes(header[:end])
        TrialLog(path).append(CELLS[0], 300.0, _metrics(True, 0.1), 0, 1)
        assert path.read_bytes().startswith(header)
        _assert_rows(TrialLog(path), CELLS[0], [(300.0, True, 0.1)])


def test_a_file_of_other_columns_is_refused(tmp_path):
    path = tmp_path / "trials.csv"
    path.write_text("cell,force_n,survived\nrobot.foot_scale=1.0,300.0,True\n")
    with pytest.raises(OutputError, match=r"not those of this camctl's trials\.csv"):
        TrialLog(path)


def test_a_whole_line_whose_value_round_or_outcome_is_not_one_is_skipped(tmp_path):
    path = tmp_path / "trials.csv"
    TrialLog(path).append(CELLS[1], 300.0, _metrics(True, 0.1), 0, 1)
    good = path.read_text().split("\n")[1]
    cell, *rest = good.split(",")
    bad = [
        ",".join([cell, "3OO.0", *rest[1:]]),  # the value
        ",".join([cell, "310.0", "0.5", *rest[2:]]),  # the round
        ",".join([cell, "320.0", *rest[1:3], "Maybe", *rest[4:]]),  # the outcome
    ]
    path.write_text(path.read_text() + "\n".join(bad) + "\n")
    assert set(TrialLog(path).rows) == {(CELLS[1], 300.0)}


def test_the_metrics_either_side_of_a_threshold_are_read_back_as_numbers_and_text(tmp_path):
    log = TrialLog(tmp_path / "trials.csv")
    log.append(CELLS[0], 300.0, {**_metrics(True, 0.1), "peak_cam_cmd_y_nms": -6.5}, 0, 1)
    log.append(CELLS[0], 301.0, _metrics(False, 0.2), 1, 1)
    out = TrialLog(tmp_path / "trials.csv").threshold_metrics(CELLS[0], 300.0, 301.0)
    assert out["peak_cam_cmd_y_nms"] == -6.5 and math.isnan(out["j_eq_x_ns"])
    assert out["fall_reason_at_min_fallen"] == "trunk_tilt"
    assert out["fall_time_s_at_min_fallen"] == 8.25


def test_a_kept_metric_a_trial_did_not_give_fails_naming_it(tmp_path):
    log = TrialLog(tmp_path / "trials.csv")
    metrics = _metrics(True, 0.1)
    del metrics["peak_cp_error_m"]
    with pytest.raises(UnknownMetricError, match="'peak_cp_error_m' not given"):
        log.append(CELLS[0], 300.0, metrics, 0, 1)


def test_a_line_that_is_not_utf8_is_skipped_and_the_others_kept(tmp_path):
    path = tmp_path / "trials.csv"
    data, last = _written(path, CELLS[0])
    path.write_bytes(data[:last] + b"\xff\xfe" + data[last:])  # a damaged block in one line
    log = TrialLog(path)
    _assert_rows(log, CELLS[0], TRIALS[:-1])
    log.append(CELLS[0], NEW[0], _metrics(NEW[1], NEW[2]), 9, 1)
    _assert_rows(TrialLog(path), CELLS[0], [*TRIALS[:-1], NEW])


def test_a_cells_cost_is_its_trials_simulated_time_from_their_push_when_branched(tmp_path):
    log = TrialLog(tmp_path / "trials.csv")
    for force, end_s in ((300.0, 24.0), (350.0, 10.5)):
        row = {**_metrics(force < 320.0, 0.1), "simulated_s": end_s, "push_start_s": 7.5}
        log.append(CELLS[0], force, row)
    log.append(CELLS[1], 300.0, {**_metrics(True, 0.1), "simulated_s": 9.0, "push_start_s": 7.5})
    assert log.simulated_s(CELLS[0], from_push=False) == 34.5
    assert log.simulated_s(CELLS[0], from_push=True) == 34.5 - 15.0
    assert TrialLog(tmp_path / "trials.csv").simulated_s(CELLS[1], from_push=True) == 1.5
