# expect: expected a mapping
[1, 2, 3]
