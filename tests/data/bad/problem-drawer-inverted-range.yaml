# expect: outer -> distance: expected a number or a [low, high] pair with low <= high
domain: drawer-v0
outer: {distance: [0.3, 0.1]}
