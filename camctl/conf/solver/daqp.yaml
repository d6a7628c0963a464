# QP backend of the CAM controllers: DAQP through its own API, warm-started from the last
# solution, its buffers kept (daqp_qpsolvers: the same solver through qpsolvers).
name: daqp
