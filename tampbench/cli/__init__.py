"""The `tampbench` command line (click): one module per command, heavy imports inside commands."""
