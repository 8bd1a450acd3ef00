# A field written directly in YAML (docs/FORMATS.md): field-frame metres, origin at the centre
# of the collection zone. Rings need not be closed here; holes are rocks or flower beds.
name: backyard
outer: [[-6, -4], [6, -4], [6, 4], [-6, 4]]
holes:
  - [[3, 1.5], [4.5, 1.5], [4.5, 2.5], [3, 2.5]]
zone: {centre: [0, 0], side: 1.0}
