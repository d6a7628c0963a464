"""``camctl budget``: what the upper body's CAM joints can deliver before a soft range binds."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

from camctl.cli.app import OverridesArg, command, console, fail, out_option
from camctl.cli.tables import rich_table
from camctl.errors import ConfigError

BUDGET_HEADERS = {
    "joint": "joint",
    "a_x_nms_per_rad_s": "A_x",
    "a_y_nms_per_rad_s": "A_y",
    "q_init_deg": "q_init",
    "soft_min_deg": "q_min",
    "soft_max_deg": "q_max",
    "hx_to_min_nms2": "H_x to min",
    "hx_to_max_nms2": "H_x to max",
    "hy_to_min_nms2": "H_y to min",
    "hy_to_max_nms2": "H_y to max",
}
"""The per-joint columns ``camctl budget`` prints, with their short headers."""
BUDGET_TOTAL_HEADERS = {
    "h_integral_nms2": "H",
    "j_eq_instant_ns": "J_eq instant",
    "j_eq_velocity_ns": "J_eq velocity",
    "j_eq_torque_cap_ns": "J_eq torque cap",
    "force_equivalent_n": "force",
}
"""Short headers of the totals ``camctl budget`` prints."""


@command
def budget(
    overrides: OverridesArg = None,
    out: Annotated[
        list[Path] | None,
        out_option(
            "CSV of the per-joint table to write; the totals go beside it "
            "(NAME-totals.csv). Default: print only."
        ),
    ] = None,
) -> None:
    """The upper body's CAM budget: what the CAM joints can deliver before a soft range binds.

    Per CAM joint at the initial pose: its A_cam column, soft range and the integral of h it
    makes driven alone to either end of its range; per push direction: the upper body's
    largest countering integral and its LIPM-equivalent impulse J_eq and force over the push.

    Example: camctl budget controller.cam.soft_ranges_deg.Waist2_Joint=[-40,40]
    """
    from camctl.budget import cam_budget
    from camctl.config import load_config
    from camctl.overrides import reject_repeats

    reject_repeats(overrides or [])
    result = cam_budget(load_config(overrides or []))
    joints = result.joints.rename(columns=BUDGET_HEADERS)[list(BUDGET_HEADERS.values())]
    joints["joint"] = joints["joint"].str.removesuffix("_Joint")
    title = "CAM joints at the initial pose (A: N m s per rad/s, q: deg, H: N m s^2)"
    console.print(rich_table(title, joints, "{:.3f}"))
    totals = result.totals.rename(columns=BUDGET_TOTAL_HEADERS)
    title = (
        f"Upper body against a {result.push_duration_s:g} s push (H: N m s^2, J_eq: N s, "
        f"force: N; omega {result.omega_rad_s:.3f} rad/s, c_z {result.com_height_m:.3f} m)"
    )
    console.print(rich_table(title, totals, "{:.2f}"))
    if out:
        target = out[0]
        try:
            target.parent.mkdir(parents=True, exist_ok=True)
            result.joints.to_csv(target, index=False)
            result.totals.to_csv(target.with_name(target.stem + "-totals.csv"), index=False)
        except OSError as exc:
            raise fail(ConfigError("--out", f"cannot write {target}: {exc.strerror}")) from None
        console.print(f"-> {target}", highlight=False)
