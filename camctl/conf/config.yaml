# camctl's top-level configuration. Every group below is a folder beside this file; pick an
# option with `group=option`, set a value with `group.key=value`.
defaults:
  - camctl_schema
  - robot: tocabi
  - sim: default
  - sensing: ideal
  - push: paper_350n
  - controller: hqp_cam
  - gains: authors_sim
  - walking: authors
  - balance: authors
  - solver: daqp
  - sweep: table1
  - _self_
