# expect: domain: unknown domain `clutered-table-v0` (did you mean `cluttered-table-v0`
domain: clutered-table-v0
