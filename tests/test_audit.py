"""The audit of early verdicts: counts, disagreements and the simulated time saved."""

import pandas as pd
import pytest

from camctl.errors import OutputError
from camctl.sweep.audit import read_audited, summarize, write_audit

ROWS = [  # outcome, early_outcome, early_time_s, simulated_s (push at 7.5 s)
    ("fell", "fell", 9.0, 10.5),
    ("survived", "survived", 11.5, 24.0),
    ("survived", "", float("nan"), 24.0),  # no early verdict: the whole trial counts
    ("fell", "survived", 12.0, 13.0),  # a disagreement
]


def _folder(tmp_path, rows=ROWS, key="push.force_n", early_stop="false", na_rep=""):
    frame = pd.DataFrame(rows, columns=["outcome", "early_outcome", "early_time_s", "simulated_s"])
    frame.insert(0, key.rsplit(".", 1)[-1], range(len(rows)))
    frame.insert(0, "cell", "controller=hqp_cam")
    frame["push_start_s"] = 7.5
    frame.to_csv(tmp_path / "trials.csv", index=False, na_rep=na_rep)
    (tmp_path / "config.yaml").write_text(f"sweep:\n  key: {key}\n  early_stop: {early_stop}\n")
    return tmp_path


@pytest.mark.parametrize("na_rep", ["", "nan"])  # "nan": as a sweep's trials.csv has it
def test_the_audit_counts_agreements_and_the_time_the_early_verdicts_save(tmp_path, na_rep):
    s = summarize(read_audited([_folder(tmp_path, na_rep=na_rep)]))
    assert (s.trials, s.early, s.disagreements, s.undecided) == (4, 3, 1, 0)
    assert s.early_fell == (1, 1) and s.early_survived == (2, 1)
    assert s.simulated_s == pytest.approx(3.0 + 16.5 + 16.5 + 5.5)
    assert s.simulated_early_s == pytest.approx(1.5 + 4.0 + 16.5 + 4.5)


def test_the_audit_writes_its_report_and_the_disagreements(tmp_path):
    summary = write_audit([_folder(tmp_path)], tmp_path / "audit")
    assert summary.disagreements == 1
    text = (tmp_path / "audit" / "audit.md").read_text()
    assert "**Disagreements: 1.**" in text
    bad = pd.read_csv(tmp_path / "audit" / "disagreements.csv")
    assert bad[["outcome", "early_outcome"]].values.tolist() == [["fell", "survived"]]


def test_an_impulse_sweep_is_audited_by_its_own_key(tmp_path):
    write_audit([_folder(tmp_path, key="push.impulse_ns")], tmp_path / "audit")
    bad = pd.read_csv(tmp_path / "audit" / "disagreements.csv")
    assert bad[["key", "value"]].values.tolist() == [["push.impulse_ns", 3]]
    assert "Searched: push.impulse_ns." in (tmp_path / "audit" / "audit.md").read_text()


def test_a_sweep_whose_trials_stopped_early_is_no_audit(tmp_path):
    with pytest.raises(OutputError, match="stopped at their early verdicts"):
        read_audited([_folder(tmp_path, early_stop="true")])


def test_a_folder_without_verdicts_is_refused(tmp_path):
    _folder(tmp_path)
    pd.DataFrame({"cell": ["a"], "force_n": [1.0]}).to_csv(tmp_path / "trials.csv", index=False)
    with pytest.raises(OutputError, match="no early verdicts recorded"):
        read_audited([tmp_path])
    with pytest.raises(OutputError, match=r"no trials\.csv"):
        read_audited([tmp_path / "none"])
