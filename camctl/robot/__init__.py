"""The TOCABI model.

MuJoCo and Pinocchio loading (``model``), foot scaling, joint groups (``joints``, their names in
``joint_names``), state conversion (``state``).
"""
