"""Running runs: each in its own process with wall-clock and memory limits."""
