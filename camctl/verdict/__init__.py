"""A trial's outcome: survived, fell or undecided, and the early verdicts that end it sooner."""
