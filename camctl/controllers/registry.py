"""Every name ``controller.name`` accepts: a variant is a module beside this one and a line here."""

from __future__ import annotations

from camctl.controllers import ControllerFactory, busy_arms, hqp_cam, qp_cam, stand, zmp_only

REGISTRY: dict[str, ControllerFactory] = {
    "stand": stand.build,
    "zmp_only": zmp_only.build,
    "qp_cam": qp_cam.build,
    "hqp_cam": hqp_cam.build,
    "busy_arms": busy_arms.build,
}
