"""The names the configuration accepts and the registries behind them agree."""

import pytest

from camctl.config import load_config
from camctl.controllers.registry import REGISTRY
from camctl.errors import ConfigError
from camctl.overrides import GROUPS, group_options


def test_every_registered_controller_is_accepted_and_every_preset_is_registered():
    for name in REGISTRY:
        assert load_config([f"controller.name={name}"]).controller.name == name
    for preset in group_options("controller"):
        assert load_config([f"controller={preset}"]).controller.name in REGISTRY
    with pytest.raises(ConfigError, match="choose one of: " + ", ".join(REGISTRY)):
        load_config(["controller.name=lqr"])


def test_every_config_group_has_options():
    for group in GROUPS:
        assert group_options(group), group


def test_every_public_name_imports():
    import camctl.hqp

    for name in camctl.hqp.__all__:
        assert hasattr(camctl.hqp, name), name
