# QP backend of the CAM controllers, through qpsolvers.
name: piqp
