"""Walking pattern: footstep plan, ZMP reference, preview-control CoM reference, swing feet."""
