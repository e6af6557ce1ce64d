"""Importers of problems published elsewhere, as tampbench problem files."""
