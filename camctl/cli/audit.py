"""``camctl audit``: the early verdicts of audit sweeps against their full trials."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from camctl.cli.app import command, console, out_option


@command
def audit(
    folders: Annotated[
        list[Path],
        typer.Argument(help="Sweep folders run with sweep.early_stop=false.", show_default=False),
    ],
    out: Annotated[list[Path], out_option("Audit folder.")] = [Path("outputs/audit")],  # noqa: B006 (typer reads the default, nothing mutates it)
) -> None:
    """Compare every trial's early verdict with its full outcome: audit.md, disagreements.csv.

    Run the sweeps with sweep.early_stop=false first: every trial then runs to its end (or its
    fall) and records the early verdict that would have ended it. Exit code 1 if any
    disagrees.

    Example: camctl sweep sweep.early_stop=false --out outputs/audit/table1 &&
    camctl audit outputs/audit/table1 --out outputs/audit
    """
    from camctl.run_folder import check_output
    from camctl.sweep.audit import write_audit

    check_output(out[0], "folder")
    summary = write_audit(folders, out[0])
    console.print((out[0] / "audit.md").read_text(), highlight=False, markup=False)
    console.print(f"-> {out[0]}", highlight=False)
    if summary.disagreements:
        raise typer.Exit(1)
