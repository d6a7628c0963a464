# Standing: every joint holds the initial keyframe pose under joint PD. No balance control.
name: stand
gravity_compensation: false
upper_body_init_deg: {}
