# QP backend of the CAM controllers, through qpsolvers.
name: osqp
