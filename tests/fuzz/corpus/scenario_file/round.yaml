preset: swarmathon-prelim
name: small round
rovers: 4
minutes: 2.5
seed: 9
strategy: ddsa
distribution: clustered
profile: ideal
arena: {side: 12, rocks: 3, zone_side: 1.0}
params:
  sonar: {rate: 10}
  world.trace_interval: 2
  strategy.gap: 0.5
start_poses: [[-1, 0], [1, 0, 3.14], [0, 1], [0, -1]]
failures: [{rover: 1, at: 30}]
