# The project's mesh-free TOCABI (models/tocabi/tocabi.xml), as the paper's simulations used it.
model: tocabi
foot_scale: 1.0          # sole length, width and forward offset; the paper's study: 1.0, 0.85, 0.7
actuators: paper_era     # paper_era (every motor +-300 N m) | catalog (newest public per-joint limits)
inertials: paper_era    # paper_era | latest (the newest public model's body inertials: a heavier head)
keyframe: front
