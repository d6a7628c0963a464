"""``python -m camctl.cli``: the command line."""

from camctl.cli import app

app()
