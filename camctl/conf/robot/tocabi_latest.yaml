# The newest public TOCABI model (2023): the paper-era bodies with that version's inertials
# (a heavier head, models/tocabi/inertials_latest.yaml) and its per-joint actuator limits and
# friction classes (models/tocabi/actuators_catalog.yaml). The paper's simulations ran on the
# paper-era model (robot=tocabi).
model: tocabi
foot_scale: 1.0
actuators: catalog
inertials: latest
keyframe: front
