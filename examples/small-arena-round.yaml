# Two rovers placed by hand in a 10 m arena built from the prelim preset.
name: small-arena-round
rovers: 2
minutes: 10
distribution: clustered
field: {preset: swarmathon-prelim, arena: {side: 10}}
start_poses: [[-1.308, 0, 0], [1.308, 0, 3.14159265]]
params:
  cubes.count: 64
