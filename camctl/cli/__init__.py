"""The camctl command line (typer): one module per command, ``app`` the application.

The only package that imports typer. Importing it registers every command and imports no
simulation library: each command imports what it needs when it runs.
"""

# The help lists the commands in the order they are imported.
from camctl.cli import run, sweep, audit, report, render, bench, show_config, budget  # noqa: I001
from camctl.cli.app import app

__all__ = ["app", "audit", "bench", "budget", "render", "report", "run", "show_config", "sweep"]
