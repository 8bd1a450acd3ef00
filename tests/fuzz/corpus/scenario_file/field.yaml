name: backyard round
rovers: 2
field:
  outer: [[-6, -4], [6, -4], [6, 4], [-6, 4]]
  holes: [[[3, 1.5], [4.5, 1.5], [4.5, 2.5], [3, 2.5]]]
  zone: {centre: [0, 0], side: 1.0}
noise: swarmathon
