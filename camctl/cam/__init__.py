"""CAM control of the upper body: the tolerance function, A_cam, and the QP / HQP controllers."""
