"""`python -m tampbench` is the `tampbench` command."""

from tampbench.cli.main import cli

cli()
