# Cargo platform: a 5 x 3 grid of steel members (24 in apart) carrying a 400 lb payload
# at its centre on four springs, landing on paper-honeycomb pads at its corners and middle.
# Units: inch, lbf, second.
name: cargo platform
units: ips

materials:
  steel: {E: 29.0e6, G: 11.2e6}

sections:
  rail: {material: steel, I: 2.07, J: 0.74}       # 4 x 2 x 1/4 in rectangular tube
  cross: {material: steel, I: 0.3393, J: 0.6786}  # the report's beam, with torsion

nodes:
  1: [0.0, 0.0]
  2: [24.0, 0.0]
  3: [48.0, 0.0]
  4: [72.0, 0.0]
  5: [96.0, 0.0]
  6: [0.0, 24.0]
  7: [24.0, 24.0]
  8: [48.0, 24.0]
  9: [72.0, 24.0]
  10: [96.0, 24.0]
  11: [0.0, 48.0]
  12: [24.0, 48.0]
  13: [48.0, 48.0]
  14: [72.0, 48.0]
  15: [96.0, 48.0]
  16: [48.0, 24.0]    # payload, on springs above the centre node 8

members:
  - {nodes: [1, 2], section: rail}
  - {nodes: [2, 3], section: rail}
  - {nodes: [3, 4], section: rail}
  - {nodes: [4, 5], section: rail}
  - {nodes: [6, 7], section: cross}
  - {nodes: [7, 8], section: cross}
  - {nodes: [8, 9], section: cross}
  - {nodes: [9, 10], section: cross}
  - {nodes: [11, 12], section: rail}
  - {nodes: [12, 13], section: rail}
  - {nodes: [13, 14], section: rail}
  - {nodes: [14, 15], section: rail}
  - {nodes: [1, 6], section: cross}
  - {nodes: [2, 7], section: cross}
  - {nodes: [3, 8], section: cross}
  - {nodes: [4, 9], section: cross}
  - {nodes: [5, 10], section: cross}
  - {nodes: [6, 11], section: cross}
  - {nodes: [7, 12], section: cross}
  - {nodes: [8, 13], section: cross}
  - {nodes: [9, 14], section: cross}
  - {nodes: [10, 15], section: cross}

springs:
  - {nodes: [8, 16], k: 2400.0}   # payload mounts (4 x 600 lb/in)

masses:
  - {node: 1, weight: 15.0}
  - {node: 2, weight: 15.0}
  - {node: 3, weight: 15.0}
  - {node: 4, weight: 15.0}
  - {node: 5, weight: 15.0}
  - {node: 6, weight: 15.0}
  - {node: 7, weight: 15.0}
  - {node: 8, weight: 15.0}
  - {node: 9, weight: 15.0}
  - {node: 10, weight: 15.0}
  - {node: 11, weight: 15.0}
  - {node: 12, weight: 15.0}
  - {node: 13, weight: 15.0}
  - {node: 14, weight: 15.0}
  - {node: 15, weight: 15.0}
  - {node: 16, weight: 400.0}

cushions:                       # 12 g design: pads sized by the report's A = W (G + 1) / S
  - {node: 1, force: 1354.2}
  - {node: 5, force: 1354.2}
  - {node: 11, force: 1354.2}
  - {node: 15, force: 1354.2}
  - {node: 3, force: 1354.2}
  - {node: 13, force: 1354.2}

drop:
  height: 18.0

analysis:
  t_end: 0.06
  output_interval: 1.0e-4
  integrator: bdf

output:
  nodes: [1, 3, 8, 16]
