# expect: table -> center: expected finite numbers
domain: cluttered-table-v0
table: {center: [.nan, 0.0]}
