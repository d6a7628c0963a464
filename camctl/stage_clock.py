"""Wall time per stage of a pipeline, measured around each block by the pipeline itself.

The blocks hold no stopwatches: ``StageClock.run(stage, block, *args)`` calls the block and adds
its wall time to the stage's total (s). One call costs about 0.3 us.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from typing import Any, TypeVar

T = TypeVar("T")


class StageClock:
    """Accumulated wall time of named stages (s).

    Args:
        stages: The stage names; ``seconds`` starts at 0 for each.
    """

    def __init__(self, *stages: str) -> None:
        self.seconds: dict[str, float] = dict.fromkeys(stages, 0.0)

    def run(self, stage: str, block: Callable[..., T], *args: Any) -> T:
        """``block(*args)``, its wall time added to ``stage``."""
        start = time.perf_counter()
        result = block(*args)
        self.seconds[stage] += time.perf_counter() - start
        return result
