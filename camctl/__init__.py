"""camctl: a command-line experiment runner for humanoid push recovery.

camctl reproduces Kim et al., "Humanoid Balance Control using Centroidal Angular Momentum based
on Hierarchical Quadratic Programming" (IROS 2022) on the 33-DoF humanoid TOCABI in MuJoCo.
"""

from camctl.gl import guard_gl_backend

guard_gl_backend()  # before anything imports MuJoCo

__version__ = "0.1.0"
