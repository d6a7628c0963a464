"""A MUJOCO_GL naming a missing library turns rendering off instead of breaking every command."""

import ctypes.util
import os
import subprocess
import sys

import pytest

from camctl import gl


def test_a_missing_offscreen_library_drops_mujoco_gl_with_one_line(monkeypatch, capsys):
    monkeypatch.setenv("MUJOCO_GL", "osmesa")
    monkeypatch.setenv(gl.UNAVAILABLE, "")  # recorded, so that the reason set below is undone
    monkeypatch.delenv(gl.UNAVAILABLE)
    monkeypatch.setattr(ctypes.util, "find_library", lambda name: None)
    gl.guard_gl_backend()
    assert "MUJOCO_GL" not in os.environ
    assert os.environ[gl.UNAVAILABLE].startswith("MUJOCO_GL=osmesa but libOSMesa")
    assert capsys.readouterr().err.count("\n") == 1


def test_an_installed_library_or_another_backend_is_left_alone(monkeypatch):
    monkeypatch.setenv("MUJOCO_GL", "egl")
    monkeypatch.setattr(ctypes.util, "find_library", lambda name: f"lib{name}.so.1")
    gl.guard_gl_backend()
    assert os.environ["MUJOCO_GL"] == "egl"
    monkeypatch.setenv("MUJOCO_GL", "glfw")
    gl.guard_gl_backend()
    assert os.environ["MUJOCO_GL"] == "glfw"


@pytest.mark.skipif(ctypes.util.find_library("OSMesa") is not None, reason="libOSMesa present")
def test_every_command_imports_with_osmesa_named_and_missing():
    env = {**os.environ, "MUJOCO_GL": "osmesa"}
    done = subprocess.run(
        [sys.executable, "-m", "camctl.cli", "--help"], env=env, capture_output=True, text=True
    )
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr and "rendering is off" in done.stderr


def test_the_offscreen_check_reports_a_dropped_backend_without_a_child(monkeypatch):
    gl.offscreen_problem.cache_clear()
    monkeypatch.setenv(gl.UNAVAILABLE, "MUJOCO_GL=osmesa but libOSMesa is not installed")
    monkeypatch.setattr(subprocess, "run", lambda *a, **k: pytest.fail("no child needed"))
    try:
        assert gl.offscreen_problem().startswith("MUJOCO_GL=osmesa")
    finally:
        gl.offscreen_problem.cache_clear()
