"""``camctl report``: figures and report.md from run and sweep folders."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from camctl.cli.app import command, console, out_option


@command
def report(
    folders: Annotated[
        list[Path],
        typer.Argument(help="Run and sweep folders (searched recursively).", show_default=False),
    ],
    out: Annotated[list[Path], out_option("Report folder.")] = [Path("outputs/report")],  # noqa: B006 (typer reads the default, nothing mutates it)
    quiet: Annotated[
        bool, typer.Option("--quiet", "-q", help="Do not list the files written.")
    ] = False,
) -> None:
    """Figures (PNG and PDF) and report.md from run and sweep folders, beside the paper's numbers.

    From run folders: desired vs commanded CAM and reference vs measured CP for every push (the
    paper's push by force beside its Figs. 6-7; any other push titled by its own values), and
    the QP weight-ratio ablation; from sweep folders: Table I, the atlas, factor studies.

    Example: camctl report reports/paper/fig6 reports/paper/table1 --out reports/paper
    """
    from camctl.report.build import build_report
    from camctl.run_folder import check_output

    check_output(out[0], "folder")
    written = build_report(folders, out[0])
    for path in [] if quiet else written:
        console.print(f"-> {path}", highlight=False)
