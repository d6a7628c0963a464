"""``camctl bench``: each controller's cost per tick against physics alone; QP backends."""

from __future__ import annotations

from pathlib import Path
from typing import TYPE_CHECKING, Annotated

import typer

from camctl.cli.app import OverridesArg, command, console, err_console, out_option
from camctl.cli.tables import rich_table
from camctl.errors import ConfigError

if TYPE_CHECKING:
    import pandas as pd


@command
def bench(
    overrides: OverridesArg = None,
    out: Annotated[
        list[Path] | None,
        out_option(
            "CSV to write (default: outputs/bench-<time>.csv); a second "
            "CSV with the backends is written beside it."
        ),
    ] = None,
    controllers: Annotated[
        str, typer.Option("--controllers", help="Comma-separated controllers to run.")
    ] = "zmp_only,qp_cam,hqp_cam",
) -> None:
    """Speed of each controller against physics alone, per stage, and QP latency per backend.

    Runs each controller on the scenario (default: the paper's Fig. 6), then the same number of
    MuJoCo steps under a PD hold, then replays the QPs recorded from the hqp_cam trial on every
    installed backend. Ratios come from one run on this machine.

    Example: camctl bench sim.duration_s=12 --controllers hqp_cam
    """
    from camctl.cli.app import timestamped_output
    from camctl.config import load_config
    from camctl.overrides import parse_overrides, reject_repeats
    from camctl.run_folder import check_output

    names = [c.strip() for c in controllers.split(",") if c.strip()]
    if not names:
        raise ConfigError("--controllers", f"names no controller ({controllers!r}); e.g. hqp_cam")
    reject_repeats(overrides or [])
    if any(
        o.key_or_group in ("controller", "controller.name")
        for o in parse_overrides(overrides or [])
    ):
        raise ConfigError("controller", "is chosen by --controllers; drop the override")
    for name in names:
        load_config([*(overrides or []), f"controller={name}"])
    target = out[0] if out else timestamped_output("bench", ".csv")
    backends_csv = target.with_name(target.stem + "-backends.csv")
    for path in (target, backends_csv):
        check_output(path, "file")
    table, backends = _run_bench(overrides or [], names)
    target.parent.mkdir(parents=True, exist_ok=True)
    table.to_csv(target, index=False)
    backends.to_csv(backends_csv, index=False)
    _print_bench_tables(table, backends)
    console.print(f"-> {target}", highlight=False)


def _run_bench(overrides: list[str], names: list[str]) -> tuple[pd.DataFrame, pd.DataFrame]:
    """The bench's two tables, its progress as plain lines on stderr.

    Plain lines, not a live spinner: a spinner redraws from a thread that takes the GIL every
    80 ms, which lands inside about 1 % of the timed QP solves (their p99).
    """
    from camctl.bench import bench as run_bench

    return run_bench(
        overrides,
        names,
        progress=lambda msg: err_console.print(f"bench: {msg}", highlight=False),
    )


def _print_bench_tables(table: pd.DataFrame, backends: pd.DataFrame) -> None:
    """Print the per-controller table (a column per controller) and the backends' (times: us)."""
    console.print(
        rich_table(
            "Per tick (us) and against physics alone",
            table.set_index("controller").T.reset_index(names=""),
        )
    )
    if len(backends):
        console.print(
            rich_table("QP latency per tick (us), problems recorded from hqp_cam", backends)
        )
