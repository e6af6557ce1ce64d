"""Reports over collected results: tables, plots and pictures (never reruns anything)."""
