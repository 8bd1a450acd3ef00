# Four rovers on the L-shaped field with two rocks, cubes spread uniformly.
name: l-field-round
rovers: 4
minutes: 20
seed: 3
strategy: random-walk
distribution: uniform
field: {geojson: l-field.geojson}
params:
  cubes.count: 128
