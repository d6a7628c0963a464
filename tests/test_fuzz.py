"""Malformed input: every case is one line naming the key, exit code 2, nothing written.

Two layers: cases generated from the schema's own rules (every bounded number below and above
its bounds and non-finite, every name misspelt, every list the wrong length or nested, every
bool a number) go through ``validate``; hand-written command lines go through the CLI in-process.
"""

import dataclasses
import math
import typing

import pytest
from typer.testing import CliRunner

from camctl.cli import app
from camctl.config import CamctlConfig, load_config, validate
from camctl.errors import ConfigError
from camctl.validation import KEY, Allowed


def _fields(obj: object, prefix: str = ""):
    """(dotted key, type hint, rule) of every leaf field of a configuration."""
    hints = typing.get_type_hints(type(obj))
    for f in dataclasses.fields(obj):
        key = f"{prefix}{f.name}"
        value = getattr(obj, f.name)
        if dataclasses.is_dataclass(value):
            yield from _fields(value, key + ".")
        else:
            yield key, hints[f.name], f.metadata.get(KEY)


def _bad_values(hint: object, rule: Allowed | None):
    """Values a field of this type and rule must refuse."""
    if hint is bool:
        return [2, "yes"]
    if hint in (int, float):
        bad = [math.nan, math.inf, -math.inf, "abc", [1.0]]
        if rule is not None:
            for bound, step in ((rule.gt, 0.0), (rule.ge, -1e-3), (rule.lt, 0.0), (rule.le, 1e-3)):
                if bound is not None:
                    bad.append(bound + step * max(1.0, abs(bound)))
        return bad
    if hint is str and rule is not None and rule.choices:
        return ["bogus", 3]
    if typing.get_origin(hint) is list and typing.get_args(hint)[0] is float:
        bad = [[[1.0]], [math.nan], "abc"]
        if rule is not None and rule.length:
            bad.append([0.0] * (rule.length + 1))
        return bad
    return []


def _replace(cfg: object, key: str, value: object) -> object:
    head, _, rest = key.partition(".")
    if not rest:
        return dataclasses.replace(cfg, **{head: value})
    return dataclasses.replace(cfg, **{head: _replace(getattr(cfg, head), rest, value)})


DEFAULTS = load_config([])
GENERATED = [
    (key, value)
    for key, hint, rule in _fields(DEFAULTS)
    if not key.startswith("sweep.axes")
    for value in _bad_values(hint, rule)
]


def test_the_generated_cases_are_many():
    assert len(GENERATED) >= 200


@pytest.mark.parametrize(("key", "value"), GENERATED, ids=[f"{k}={v!r}" for k, v in GENERATED])
def test_a_value_its_field_does_not_allow_is_refused_naming_the_key(key, value):
    cfg = _replace(DEFAULTS, key, value)
    assert isinstance(cfg, CamctlConfig)
    with pytest.raises(ConfigError) as err:
        validate(cfg)
    assert err.value.key.startswith(key), (err.value.key, key)
    assert "\n" not in str(err.value)


runner = CliRunner()


def _assert_one_line_exit_2(result, message, folder) -> None:
    """One line on stderr that starts camctl's error and holds message; exit 2; no files."""
    assert result.exit_code == 2, result.output
    lines = [line for line in result.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and lines[0].startswith("camctl: error: "), result.stderr
    assert message in lines[0]
    assert "Traceback" not in result.output
    assert list(folder.iterdir()) == []


BASE = ["sim.duration_s=0.5", "push.start_s=0.1"]
COMMAND_LINES = [
    (["push.duration_s=inf"], "push.duration_s"),
    (["push.direction=[[1],0,0]"], "push.direction[0]"),
    (["sim.dt_s=10"], "sim.dt_s"),
    (["sim.dt_s=1e-12"], "sim.dt_s"),
    (["sim.duration_s=inf", "push=none"], "sim.duration_s"),
    (["sim.duration_s=1e-6", "push=none"], "sim.duration_s"),
    (["sim.fall.min_pelvis_height_m=5"], "sim.fall.min_pelvis_height_m"),
    (["push.force_n=" + "9" * 5000], "push.force_n"),
    (["robot.foot_scale=1e9"], "robot.foot_scale"),
    (["push.force_n=1e308"], "push.force_n"),
    (["push.direction=[nan,0,0]"], "push.direction[0]"),
    (["push.duration_s=1e-9"], "push.duration_s"),
    (["push=none", "push.force_n=100"], "push.duration_s"),
    (["sim.log_every=100000"], "sim.duration_s"),
    (["sim.snapshot_times_s=[-1]"], "sim.snapshot_times_s[0]"),
    (["controller.cam.w_cam=nan"], "controller.cam.w_cam"),
    (["controller.gravity_compensation=2"], "controller.gravity_compensation"),
    (["controller.cam.on_failure=explode"], "controller.cam.on_failure"),
    (["balance.zmp.moment_cutoff_hz=-5"], "balance.zmp.moment_cutoff_hz"),
    (["sim.dt_s=0.0007", "push.duration_s=0.1234"], "push.duration_s"),
    (["push.force_n=1", "push.force_n=2"], "push.force_n: given twice"),
    (["push=none", "push=paper_317n"], "push: given twice"),
    (["--out", "elsewhere"], "--out: given 2 times; give it once"),
    ([""], "overrides: '' is not key=value"),
    (["="], "overrides: = is not key=value"),
    (["push.force_n=\u0661\u0662"], "push.force_n: cannot read the value"),
    (["push.force_n=\x07"], "push.force_n: cannot read the value of 'push.force_n=\\x07'"),
    (["push.force_n=[1,2]"], "push.force_n"),
    (["push.direction=[1,0]"], "push.direction: must have 3 elements"),
    (["gains.joints.L_Knee_Joint=[-1,2]"], "gains.joints.L_Knee_Joint[0]"),
    (["controller.cam.soft_ranges_deg.Waist2_Joint=[20,-20]"], "Waist2_Joint: must be [min, max]"),
    (["controller.cam.soft_ranges_deg.Foo_Joint=[1,2]"], "Foo_Joint: unknown key"),
    (["walking.step_s=0.1"], "walking.step_s: must exceed"),
    (["controller.cam.eps_h_min_nms=5"], "controller.cam.eps_h_min_nms: must be below"),
    (["balance.cmp.damping_limit=True"], "balance.cmp.damping_limit: unknown name 'True'"),
    (["robot.inertials=heavy"], "robot.inertials: unknown name 'heavy'"),
    (["~push"], "~push"),
    (["+push.extra=1"], "push.extra: adding or deleting keys is not allowed"),
    (["push.body=nobody"], "push.body: the model has no body 'nobody'"),
    (["push.body=world"], "push.body: 'world' does not move with the robot"),
    (["push=null"], "push: unknown option None; choose one of: none, paper_317n"),
    (["controller=null"], "controller: unknown option None; choose one of: busy_arms"),
    (["push=../push/none"], "push: unknown option '../push/none'"),
    (["push=[none]"], "push: unknown option ['none']"),
    (["push.force_n=1,2"], "push.force_n: 'push.force_n=1,2' lists several values"),
    (["push@other=none"], "push: a package (@) is not allowed"),
    (["push.force_n=300"] * 10_000, "push.force_n: given twice"),
    ([f"push.key{i}=1" for i in range(10_000)], "given; at most 1000, one per key"),
    (["sim.snapshot_times_s=[" + ",".join(["1.0"] * 20_000) + "]"], "sim.snapshot_times_s: the"),
]
SWEEP_LINES = [
    (["--axis", "push.force_n=100,200"], "--axis push.force_n: is what the sweep searches"),
    (["sweep.key=push.direction"], "sweep.key: 'push.direction' is not a number"),
    (["sweep.key=robot.foot_scale"], "sweep.branch: a branch may change only the push"),
    (["--axis", "robot.foot_scale=1.0,1.0"], "--axis robot.foot_scale: lists a value twice"),
    (["--axis", "robot.foot_scale=1.0", "--axis", "robot.foot_scale=0.7"], "given twice"),
    (["robot.foot_scale=0.7", "--axis", "robot.foot_scale=1.0"], "given twice"),
    (["sweep.jobs=1", "--jobs", "2"], "sweep.jobs: given twice"),
    (["--out", "elsewhere"], "--out: given 2 times; give it once"),
    (["--axis", "robot.foot_scale"], "--axis: 'robot.foot_scale' is not KEY=V1,V2,..."),
    (["sweep.hi=inf"], "sweep.hi: must be a finite number"),
    (["sweep.retries=-1"], "sweep.retries: must be a finite number in [0, 10]"),
    (["--axis", "robot.foot_scale=[1.0,0.7]"], "--axis robot.foot_scale: cannot read the value"),
    (["--axis", "robot.foot_scale=@"], "--axis robot.foot_scale: cannot read the value '@'"),
    (["--axis", "robot.foot_scale=*a"], "--axis robot.foot_scale: cannot read the value '*a'"),
    (["--axis", "robot.foot_scale=!!python/object/apply:os.system [id]"], "cannot read"),
    (["--axis", "robot.foot_scale=1.0,,0.7"], "--axis robot.foot_scale: has an empty value"),
    (["--axis", "robot.foot_scale=1,1.0"], "--axis robot.foot_scale: lists a value twice"),
    (["--axis", "robot.foot_scale=1e0,1"], "--axis robot.foot_scale: lists a value twice"),
    (["--axis", "robot.foot_scale=0.7,null"], "--axis robot.foot_scale: has a null value"),
    (["--axis", "sweep.lo=100,200"], "--axis sweep.lo: sweep.* keys set the search itself"),
    (
        ["--axis", "robot.foot_scale=" + ",".join(f"{0.5 + i * 1e-4:.4f}" for i in range(5000))],
        "--axis: the grid has 5000 cells; at most 1000",
    ),
    (["push.body=world", "--axis", "robot.foot_scale=1"], "push.body: 'world' does not move"),
    (["push=none", "--axis", "robot.foot_scale=1"], "push.duration_s: is 0"),
    (["--axis", "push=paper_350n,none"], "push.duration_s: is 0"),
]


@pytest.mark.parametrize(("argv", "message"), SWEEP_LINES, ids=[m[:60] for _, m in SWEEP_LINES])
def test_a_malformed_sweep_is_one_line_exit_2_and_writes_nothing(tmp_path, argv, message):
    result = runner.invoke(app, ["sweep", *argv, "--out", str(tmp_path / "sweep")])
    _assert_one_line_exit_2(result, message, tmp_path)


@pytest.mark.parametrize(("argv", "message"), COMMAND_LINES, ids=[m[:60] for _, m in COMMAND_LINES])
def test_a_malformed_command_line_is_one_line_exit_2_and_writes_nothing(tmp_path, argv, message):
    result = runner.invoke(app, ["run", *BASE, *argv, "-q", "--out", str(tmp_path / "run")])
    _assert_one_line_exit_2(result, message, tmp_path)


@pytest.mark.parametrize("direction", ["[1e300,1e300,0]", "[1e-300,0,0]"])
def test_a_huge_or_tiny_direction_is_normalised_without_overflow(direction):
    from camctl.robot.model import load_robot
    from camctl.trial import _push

    cfg = load_config([f"push.direction={direction}", "push.force_n=350"])
    push = _push(cfg, load_robot())
    assert math.isclose(push.peak_n, 350.0, rel_tol=1e-12)
