"""The cached composition equals Hydra's composition of every override, value for value."""

import re

import pytest
from omegaconf import OmegaConf
from test_fuzz import COMMAND_LINES, SWEEP_LINES

from camctl.config import compose_config, hydra_compose
from camctl.errors import ConfigError
from camctl.overrides import GROUPS, group_options, parse_overrides

PRESETS = [[f"{group}={option}"] for group in GROUPS for option in group_options(group)]
MIXED = [
    ["push.force_n=300", "controller=qp_cam", "controller.cam.w_cam=2", "controller=zmp_only"],
    ["controller=qp_cam", "push.force_n=1", "push.force_n=2", "push=none"],
    ["gains=stiff_elbows", "gains.joints.L_Knee_Joint=[1,2]", "robot.foot_scale=0.7"],
    ["controller.cam.soft_ranges_deg={Waist2_Joint:[-30,30]}", "controller=busy_arms"],
]


def _parses(overrides):
    try:
        parse_overrides(overrides)
    except ConfigError:
        return False
    return True


FUZZ = [
    argv
    for argv, _ in [*COMMAND_LINES, *SWEEP_LINES]
    if not argv[0].startswith("--") and _parses(argv)  # refused before composing: equal anyway
]


def _outcome(compose, overrides):
    """The composed config as YAML (NaN equal to NaN), or the ConfigError's message."""
    try:
        return OmegaConf.to_yaml(compose(overrides))
    except ConfigError as exc:
        return f"error: {exc}"


def _reference(overrides):
    """Before the cache: the checks of parse_overrides, then Hydra with every override."""
    parse_overrides(overrides)
    return hydra_compose(tuple(overrides))


@pytest.mark.parametrize("overrides", [*PRESETS[:3], *MIXED], ids=str)
def test_the_cached_composition_equals_hydras(overrides):
    assert _outcome(compose_config, overrides) == _outcome(_reference, overrides)


@pytest.mark.slow
@pytest.mark.parametrize("overrides", [*PRESETS[3:], *FUZZ], ids=str)
def test_the_cached_composition_equals_hydras_for_every_preset_and_fuzz_case(overrides):
    assert _outcome(compose_config, overrides) == _outcome(_reference, overrides)


def test_a_composition_is_a_copy_a_caller_cannot_change_for_the_next():
    first = compose_config(["push=none"])
    first.push.force_n = 123.0
    assert compose_config(["push=none"]).push.force_n != 123.0


@pytest.mark.parametrize(
    ("override", "message"),
    [
        ("push.forc=3", "push.forc: unknown key; allowed keys in push: force_n"),
        ("pushh.force_n=3", "pushh.force_n: unknown key; top-level keys"),
        ("push.force_n=-5", "push.force_n: must be a finite number in [0, 100000]"),
        ("controller.name=lqr", "controller.name: unknown name 'lqr'; choose one of: stand"),
        ("push.direction=[1,nan,0]", "push.direction[1]: must be a finite number"),
    ],
)
def test_a_refused_key_or_value_is_refused_before_hydra_composes(monkeypatch, override, message):
    import camctl.config

    monkeypatch.setattr(camctl.config, "hydra_compose", lambda *a: pytest.fail("composed"))
    camctl.config._composed_groups.cache_clear()
    try:
        with pytest.raises(ConfigError, match=re.escape(message)):
            camctl.config.load_config([override])
    finally:
        camctl.config._composed_groups.cache_clear()


def test_a_value_omegaconf_converts_is_left_to_composition():
    assert compose_config(["push.force_n='350'"]).push.force_n == 350.0
    with pytest.raises(ConfigError, match="could not be converted to Integer"):
        compose_config(["sim.log_every=0.5"])
