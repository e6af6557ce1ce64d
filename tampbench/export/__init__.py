"""Exports of a results folder for the tools of the field (Downward Lab, OMPL's Planner Arena)."""
