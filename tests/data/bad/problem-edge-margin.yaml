# expect: objects -> edge_margin: the table (0.8 x 1.2 m) is too small
domain: cluttered-table-v0
objects: {edge_margin: 0.7}
