"""Balance: CP feedback, CMP decomposition (Algorithm 1), ZMP control, leg IK, gravity."""
