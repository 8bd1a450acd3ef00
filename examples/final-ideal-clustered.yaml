# The final round without sensor noise: a baseline that isolates the strategy from the sensors.
preset: swarmathon-final
name: final-ideal-clustered
minutes: 30
seed: 1
distribution: clustered
noise: ideal
arena: {rocks: 4}
params:
  cubes: {count: 256, clusters: 4}
  gripper.success_probability: 0.9   # applied after the profile: overrides ideal's 1.0
