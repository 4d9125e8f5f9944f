# Stops after 1000 fixed steps of 10 us (analysis.max_steps), at t = 0.01 s of 0.05 s.
units: ips
nodes: {1: [0, 0]}
masses: [{node: 1, weight: 20}]
cushions: [{node: 1, force: 247}]
drop: {height: 18}
analysis: {t_end: 0.05, output_interval: 1.0e-3, integrator: rk4, h: 1.0e-5, max_steps: 1000}
