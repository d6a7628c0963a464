"""camctl: a command-line experiment runner for humanoid push recovery.

camctl reproduces Kim et al., "Humanoid Balance Control using Centroidal Angular Momentum based
on Hierarchical Quadratic Programming" (IROS 2022) on the 33-DoF humanoid TOCABI in MuJoCo.
"""

__version__ = "0.1.0"
