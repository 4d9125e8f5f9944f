units: ips
nodes: {1: [0, 0], 2: [12, 0]}
colour: red
