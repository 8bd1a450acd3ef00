# The preliminary round with six rocks placed by seed, and sonars four times noisier than the
# competition rovers' (docs/SCENARIOS.md).
preset: swarmathon-prelim-rocks
name: prelim-rocks-noisy-sonar
seed: 7
strategy: random-walk
distribution: power-law
noise: swarmathon
params:
  sonar: {noise_sigma: 0.02}
  strategy.step_length: 0.5
