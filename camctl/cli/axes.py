"""``camctl sweep --axis KEY=V1,V2,...``: the grid's axes from the command line."""

from __future__ import annotations

from camctl.errors import ConfigError


def parse_axes(axes: list[str], overrides: list[str]) -> dict[str, list[object]]:
    """The --axis options as sweep axes.

    Raises:
        ConfigError: A malformed axis, a key given twice (as two axes, or as an axis and an
            override), or a value listed twice.
    """
    from camctl.config import check_grid_size
    from camctl.overrides import parse_overrides

    parsed: dict[str, list[object]] = {}
    given = {o.key_or_group for o in parse_overrides(overrides)}
    for text in axes:
        key, values = _parse_axis(text)
        if key in parsed or key in given:
            raise ConfigError(
                f"--axis {key}", "given twice; give each key once, as an axis or an override"
            )
        if key.split(".")[0] == "sweep":
            raise ConfigError(
                f"--axis {key}", "sweep.* keys set the search itself and cannot be an axis"
            )
        if len(set(map(_identity, values))) != len(values):
            raise ConfigError(f"--axis {key}", f"lists a value twice: {values}")
        parsed[key] = values
    check_grid_size(parsed, "--axis")
    return parsed


def _identity(value: object) -> object:
    """What makes two axis values the same cell: numbers by value (1 and 1.0), else the text."""
    if isinstance(value, int | float) and not isinstance(value, bool):
        return ("number", value)  # 1 == 1.0, and their hashes agree
    return repr(value)


YAML_MARKS = ("!", "&", "*", "@", "`", "[", "{", "|", ">", "%")
"""How a YAML tag, anchor, alias, reserved mark, collection or block begins: no axis value."""


def _parse_axis(axis: str) -> tuple[str, list[object]]:
    """KEY=V1,V2,... -> (KEY, [V1, V2, ...]) with YAML-typed values.

    Raises:
        ConfigError: The axis is not KEY=V1,V2,...
    """
    key, sep, values = axis.partition("=")
    if not sep or not key or not values:
        raise ConfigError(
            "--axis", f"'{axis}' is not KEY=V1,V2,...; e.g. robot.foot_scale=1.0,0.85,0.7"
        )
    return key, [_axis_value(key, text) for text in values.split(",")]


def _axis_value(key: str, text: str) -> object:
    """One value of an axis, read by Hydra's parser as a cell's override will be.

    So ``1e0`` is the number 1.0 here as in the cell (YAML would read it as text, and the grid
    would get two equal cells for ``1e0,1``).

    Raises:
        ConfigError: An empty or null value, a YAML or Hydra mark (a tag, an anchor, an alias,
            a bracket), or one Hydra cannot read as a number, true / false or a name.
    """
    from camctl.overrides import parse_overrides

    unreadable = ConfigError(
        f"--axis {key}",
        f"cannot read the value {text[:60]!r}; values are numbers, true / false or names "
        "(a list-valued key cannot be an axis)",
    )
    if text.lstrip().startswith(YAML_MARKS):
        raise unreadable
    if not text.strip():
        raise ConfigError(f"--axis {key}", "has an empty value; give KEY=V1,V2,...")
    try:
        [override] = parse_overrides([f"{key}={text}"])
    except ConfigError:
        raise unreadable from None
    value = override.value()
    if value is None:
        raise ConfigError(f"--axis {key}", "has a null value; give KEY=V1,V2,...")
    if not isinstance(value, int | float | str | bool):
        raise unreadable
    return value
