"""The OpenGL back-end MuJoCo is told to use (``MUJOCO_GL``), checked before MuJoCo is imported.

MuJoCo loads the back-end named by ``MUJOCO_GL`` when it is imported, so with
``MUJOCO_GL=osmesa`` and no libOSMesa, or a value MuJoCo does not know, every command would die
at import, including those that render nothing. Only the report's snapshot strip renders; so
when the value is unknown or the named library is missing, the variable is dropped (MuJoCo then
imports without an off-screen context), one line says why,
and the strip is skipped with that reason.
"""

from __future__ import annotations

import ctypes.util
import functools
import os
import platform
import subprocess
import sys

LIBRARIES = {"osmesa": ("OSMesa", "libosmesa6"), "egl": ("EGL", "libegl1")}
"""The library each off-screen back-end needs, and its Debian package."""
UNAVAILABLE = "CAMCTL_GL_UNAVAILABLE"
"""Set to the reason when ``MUJOCO_GL`` was dropped."""


OFF = ("disable", "disabled", "off", "false", "0")
"""The values by which MuJoCo turns rendering off."""
ON = ("enable", "enabled", "on", "true", "1", "glfw", "")
"""The values MuJoCo accepts on every system; ``valid_backends`` adds the system's own."""


def valid_backends(system: str | None = None) -> tuple[str, ...]:
    """Every ``MUJOCO_GL`` value MuJoCo accepts on this system (its ``gl_context`` module)."""
    own = {"Linux": ("glx", "egl", "osmesa"), "Windows": ("wgl",), "Darwin": ("cgl",)}
    return OFF + ON + own.get(system or platform.system(), ())


def _problem(backend: str) -> str:
    """Why MuJoCo would fail to import with this ``MUJOCO_GL`` (lower case), or ""."""
    if backend not in valid_backends():
        shown = ", ".join(v for v in valid_backends() if v)
        return f"MUJOCO_GL={backend} is not a back-end MuJoCo knows (one of: {shown})"
    if backend in LIBRARIES:
        library, package = LIBRARIES[backend]
        if ctypes.util.find_library(library) is None:
            return f"MUJOCO_GL={backend} but lib{library} is not installed (Debian: {package})"
    return ""


def guard_gl_backend() -> None:
    """Drop ``MUJOCO_GL`` if MuJoCo would not import with it.

    That is an unknown value, or an off-screen back-end whose library is not installed.
    """
    reason = _problem(os.environ.get("MUJOCO_GL", "").lower().strip())
    if not reason:
        return
    del os.environ["MUJOCO_GL"]
    os.environ[UNAVAILABLE] = reason
    print(f"camctl: {reason}; rendering is off", file=sys.stderr)


PROBE = (
    "import mujoco; m = mujoco.MjModel.from_xml_string('<mujoco><worldbody/></mujoco>'); "
    "mujoco.Renderer(m, 8, 8).close()"
)


@functools.lru_cache(maxsize=1)
def offscreen_problem() -> str:
    """Why this environment cannot render (empty if it can), asked once of a child process.

    A failed OpenGL context can abort the process that tried it (a second attempt does, with
    MuJoCo's GLFW back-end and no display), so the report asks a child before rendering.
    """
    if os.environ.get(UNAVAILABLE):
        return os.environ[UNAVAILABLE]
    try:
        done = subprocess.run(
            [sys.executable, "-c", PROBE], capture_output=True, text=True, timeout=120
        )
    except (OSError, subprocess.SubprocessError) as exc:
        return f"no OpenGL context ({exc})"
    if done.returncode == 0:
        return ""
    last = (done.stderr.strip().splitlines() or ["no OpenGL context"])[-1]
    return f"no OpenGL context ({last[:200]})"
