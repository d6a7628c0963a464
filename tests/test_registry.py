"""The names the configuration accepts and the registries behind them agree."""

from camctl.config import CONTROLLERS, GROUPS, group_options
from camctl.controllers import REGISTRY


def test_every_accepted_controller_name_has_a_factory_and_a_preset():
    assert set(CONTROLLERS) == set(REGISTRY)
    assert set(CONTROLLERS) <= set(group_options("controller"))


def test_every_config_group_has_options():
    for group in GROUPS:
        assert group_options(group), group


def test_every_public_name_imports():
    import camctl.hqp
    import camctl.robot

    for module in (camctl.hqp, camctl.robot):
        for name in module.__all__:
            assert hasattr(module, name), (module.__name__, name)
