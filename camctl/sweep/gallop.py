"""The gallop of a threshold search from a guess: away from it, the step doubling.

The guess g first (with several probes a round, g + s, g - s, g + 2 s, ... too; s the first
step), then on along the direction the outcomes point, the step doubling: g, g + s, g + 3 s,
g + 7 s, ... until a survived and a fallen value bracket the threshold, or the next point
would leave the bracket.
"""

from __future__ import annotations

from collections.abc import Sequence

from camctl.sweep.fall_times import on_grid


class Gallop:
    """Where a search gallops next.

    Args:
        guess: The first point (on the resolution grid).
        step: The first step away from it (the key's unit).
        resolution: The search's resolution.
    """

    def __init__(self, guess: float, step: float, resolution: float) -> None:
        self.point, self.step, self.resolution = guess, step, resolution
        self.direction = 0  # +1 up, -1 down once the outcomes point one way

    def points(self, probes: int, lo: float, hi: float) -> list[float]:
        """This round's points inside the bracket (lo, hi), ``probes`` of them at most.

        The first round: the guess, then alternately above and below it; later rounds the
        next point and on along the direction.
        """
        g, s = self.point, self.step
        if self.direction == 0:
            offsets = [0, *((i // 2 + 1) * (1 if i % 2 == 0 else -1) for i in range(probes - 1))]
        else:
            offsets = [self.direction * (2**j - 1) for j in range(probes)]
        points = {on_grid(g + o * s, self.resolution) for o in offsets}
        return sorted(p for p in points if lo < p < hi) or [g]

    def advance(self, values: Sequence[float], survived: bool, lo: float, hi: float) -> bool:
        """On after a round whose outcomes all point one way (``survived``: up).

        Returns:
            False once the next point would reach the bracket's end (lo, hi).
        """
        d = 1 if survived else -1
        g, s = self.point, self.step
        if self.direction == 0:  # the round around the guess: on from its farthest point
            ahead = [v for v in values if (v - g) * d > 0]
            farthest = max(ahead, key=lambda v: abs(v - g)) if ahead else g
            nxt, step = farthest + d * s * 2 ** len(ahead), s * 2 ** (len(ahead) + 1)
        else:
            n = len(values)
            nxt, step = g + d * s * (2**n - 1), s * 2**n
        self.direction, nxt = d, on_grid(nxt, self.resolution)
        if not lo < nxt < hi:
            return False
        self.point, self.step = nxt, step
        return True
