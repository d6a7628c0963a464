"""The 2 kHz loop reproduces a stored trace: any change of results is a deliberate one.

tests/data/golden_hqp_cam.csv (hqp_cam, a 350 N push at 1.0 s of a 1.6 s trial, 0.5 s stand) was
first written before the loop's speed work and re-recorded once since, when Algorithm 1's damping
limit took the authors' form (``balance.cmp.damping_limit=mirrored`` still gives the first
trace to 2e-10). Regenerate it only when a change of results is intended, and say so in the
commit.

The tolerance is relative 1e-7: the trace was recorded on an Intel machine, and on an AMD EPYC
(AVX2, no AVX-512) the same code and package versions give the vertical foot forces at
touchdowns 2.3e-8 apart in relative terms (1.9e-7 N; every other column within 1e-9): the
contact solver's floating point, not a change of results. A change of a gain by one part in
a million already moves the trace by more than that.
"""

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from camctl.config import load_config
from camctl.trial import run_trial

GOLDEN = Path(__file__).parent / "data" / "golden_hqp_cam.csv"
OVERRIDES = [
    "controller=hqp_cam",
    "push.start_s=1.0",
    "push.force_n=350",
    "sim.duration_s=1.6",
    "walking.stand_s=0.5",
]


@pytest.mark.parametrize("solver", ["daqp", "daqp_qpsolvers"])
def test_the_loop_reproduces_the_golden_trace(solver):
    """The trace was recorded through qpsolvers; DAQP's own API (the default) reproduces it."""
    golden = pd.read_csv(GOLDEN)
    ts = run_trial(load_config([*OVERRIDES, f"solver={solver}"])).timeseries[golden.columns]
    assert len(ts) == len(golden)
    np.testing.assert_allclose(
        ts.to_numpy(), golden.to_numpy(), rtol=1e-7, atol=1e-9, equal_nan=True
    )
    assert golden["cam_cmd_y_nms"].min() < -1.0  # the trace does exercise the HQP
