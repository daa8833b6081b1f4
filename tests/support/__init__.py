"""Shared test helpers: the repository's root, harnesses for the firmware and the SIL."""
from pathlib import Path

TOP = Path(__file__).resolve().parents[2]
