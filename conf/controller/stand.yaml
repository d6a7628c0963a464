# Standing: every joint holds the initial keyframe pose under joint PD. No balance control.
name: stand
