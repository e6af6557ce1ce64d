"""Non-monotonic rearrangement (Lagriffoul et al. 2018): objects to their goals, past others
that must leave theirs and come back."""
