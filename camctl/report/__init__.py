"""Figures and tables from run and sweep folders: pure functions of their CSV files."""
