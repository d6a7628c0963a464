"""Data frames as rich tables on the terminal."""

from __future__ import annotations

from typing import TYPE_CHECKING

from rich.table import Table

if TYPE_CHECKING:
    import pandas as pd


def rich_table(title: str, df: pd.DataFrame, float_format: str = "{:.3g}") -> Table:
    """A titled table of a data frame: numbers right-aligned, floats in ``float_format``."""
    import pandas as pd

    table = Table(title=title)
    for column in df.columns:
        table.add_column(
            str(column), justify="right", no_wrap=not pd.api.types.is_numeric_dtype(df[column])
        )
    for _, row in df.iterrows():
        table.add_row(*(float_format.format(v) if isinstance(v, float) else str(v) for v in row))
    return table
