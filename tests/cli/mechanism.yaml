# A straight line of members with torsion and no rotary inertia: the roll of the line is a
# massless mechanism.
units: ips
materials:
  steel: {E: 29.0e6, G: 11.2e6}
sections:
  bar: {material: steel, I: 0.3393, J: 0.6786}
nodes: {1: [0, 0], 2: [12, 0], 3: [24, 0]}
members:
  - {nodes: [1, 2], section: bar}
  - {nodes: [2, 3], section: bar}
masses:
  - {node: 1, weight: 10}
  - {node: 2, weight: 10}
  - {node: 3, weight: 10}
