# expect: objects -> blocked: at most min(green, red) = 1 goals can be blocked, got 2
domain: rearrangement-v0
name: too-many-blocked
objects: {green: 1, red: 3, blocked: 2}
