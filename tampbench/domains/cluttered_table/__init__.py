"""The paper's cluttered-table domain: pick a target from a table crowded with cylinders (side grasps)."""
