"""Headless simulation: rollout, metrics and rendering of recorded states."""
