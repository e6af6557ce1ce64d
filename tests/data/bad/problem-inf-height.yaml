# expect: table -> height
domain: cluttered-table-v0
table: {height: .inf}
