"""Loss-factor (hysteretic) springs k (1 + i eta): moved to :mod:`rotorlib.supports.hysteretic`.

This module re-exports them so that ``from rotorlib.hysteretic import LossFactorSpring`` keeps working.

Notebook: 04_support_models.ipynb
"""
from .supports.hysteretic import MAX_LOSS_FACTOR, LossFactorBearing, LossFactorSpring  # noqa: F401

__all__ = ["MAX_LOSS_FACTOR", "LossFactorBearing", "LossFactorSpring"]
