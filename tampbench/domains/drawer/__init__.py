"""The paper's object-in-a-drawer domain (section V.A). So far: its geometry (issue 3 is open)."""
