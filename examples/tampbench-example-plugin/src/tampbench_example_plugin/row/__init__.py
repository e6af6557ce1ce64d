"""A tiny domain: cylinders in a row across a table, the last one to be held."""
