# A model that sets every key of the contract's first version (for the writer's round trip).
name: every key
units: si
gravity: 9.81
materials:
  steel: {E: 2.1e11, G: 8.1e10}
sections:
  beam: {material: steel, I: 8.0e-6, J: 1.2e-5}
  stiff: {EI: 5.0e6, GJ: 2.0e6}
nodes:
  1: [0.0, 0.0]
  2: [1.0, 0.0]
  3: [1.0, 1.0]
  4: [0.0, 1.0]
  5: [0.5, 0.5]
members:
  - {nodes: [1, 2], section: beam}
  - {nodes: [2, 3], section: stiff}
  - {nodes: [3, 4], section: beam}
  - {nodes: [4, 1], section: stiff}
springs:
  - {nodes: [1, 5], k: 2.0e5}
dampers:
  - {nodes: [3, 5], c: 150.0}
masses:
  - {node: 1, mass: 40.0, Ix: 0.5, Iy: 0.7}
  - {node: 3, weight: 300.0}
  - {node: 5, mass: 12.0}
loads:
  - {node: 2, force: -500.0}
cushion_materials:
  honeycomb: {stress: 4.0e5, modulus: 2.0e7, densification_strain: 0.7, layer: 0.0127}
  foam:
    modulus: 1.0e7
    curve: [[0.0, 0.0], [0.05, 2.0e5], [0.5, 2.5e5], [0.8, 1.5e6]]
cushions:
  - {node: 1, force: 3000.0, gap: 0.002}
  - {node: 2, material: honeycomb, area: 0.01, thickness: 0.1, stroke: 0.06, law: elastic_plastic}
  - {node: 4, material: foam, area: 0.02, thickness: 0.15, law: elastic_plastic}
drop:
  velocity: -7.0
damping:
  ratio: 0.02
  f1: 5.0
  f2: 200.0
analysis:
  t_end: 0.05
  output_interval: 0.001
  integrator: adams
  rtol: 1.0e-7
  atol: 1.0e-11
  h: 1.0e-5
  cushion_law: report
  max_steps: 500000
  newton_solver: direct
  event_window: 1.0e-5
output:
  nodes: [1, 3, 5]
