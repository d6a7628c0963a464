# DAQP through qpsolvers (a new Problem per level per tick), to compare with the native path.
name: daqp_qpsolvers
