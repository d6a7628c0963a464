"""The schema's defaults are the configuration camctl runs with when given no override."""

import dataclasses

from omegaconf import MISSING

from camctl.config import load_config
from camctl.schema import CamctlConfig


def _defaults(cls: type, prefix: str = "") -> dict[str, object]:
    """Every leaf field's dataclass default by dotted key; MISSING where a preset gives it."""
    out: dict[str, object] = {}
    for f in dataclasses.fields(cls):
        key = f"{prefix}{f.name}"
        if f.default_factory is not dataclasses.MISSING:
            value = f.default_factory()
        else:
            value = f.default
        if dataclasses.is_dataclass(value):
            out.update(_defaults(type(value), key + "."))
        else:
            out[key] = value
    return out


def _leaves(obj: object, prefix: str = "") -> dict[str, object]:
    out: dict[str, object] = {}
    for f in dataclasses.fields(obj):
        value = getattr(obj, f.name)
        if dataclasses.is_dataclass(value):
            out.update(_leaves(value, f"{prefix}{f.name}."))
        else:
            out[f"{prefix}{f.name}"] = value
    return out


def test_every_schema_default_is_the_value_conf_resolves_to():
    defaults, resolved = _defaults(CamctlConfig), _leaves(load_config([]))
    assert defaults.keys() == resolved.keys()
    differ = {k: (v, resolved[k]) for k, v in defaults.items() if v != MISSING and v != resolved[k]}
    assert differ == {}
    # Only the preset tables have no schema default: the joint gains, the initial upper-body
    # pose and the sweep's grid.
    assert sorted(k for k, v in defaults.items() if v == MISSING) == [
        "controller.upper_body_init_deg",
        "gains.joints",
        "sweep.axes",
    ]
