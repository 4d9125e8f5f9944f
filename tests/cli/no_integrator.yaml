# A model whose analysis names no integrator: auto chooses one (exact for a model this small)
# and says which and why, on the terminal and in summary.json.
units: ips
nodes: {1: [0, 0], 2: [20, 0]}
springs:
  - {nodes: [1, 2], k: 2000.0}
masses:
  - {node: 1, weight: 10}
  - {node: 2, weight: 10}
cushions:
  - {node: 1, force: 60}
  - {node: 2, force: 60}
drop: {velocity: -100}
analysis: {t_end: 0.02, output_interval: 0.001}
