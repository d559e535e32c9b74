"""Monitors: stop conditions that raise events."""
