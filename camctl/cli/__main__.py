"""``python -m camctl.cli``: the command line."""

from camctl.cli.app import main

main()
