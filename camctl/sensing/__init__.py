"""What the controller sees of the simulated robot: sensor noise and bias, and the latency."""
