geojson: no-such-field.geojson
zone: {centre: [1, 1], side: 0.5}
