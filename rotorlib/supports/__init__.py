"""Supports: springs and the chains they form, acting on the translations (u, w) of one rotor node.

Every support is a chain  rotor node -- spring 0 -- mass 0 -- spring 1 -- ... -- frame
(:class:`ChainSupport`). A spring is a :class:`Spring`: a 2x2 complex dynamic stiffness on
(x, z). One module per family:

* :mod:`.base` -- the :class:`Spring` base (what a support element must give) and its checks;
* :mod:`.chain` -- :class:`ChainSupport`: condensation (GEP, Eq. (10)), DOF addition data,
  back-substitution, static sag;
* :mod:`.linear` -- :class:`LinearSpring` K + i Omega C and :class:`LinearBearing`;
* :mod:`.hysteretic` -- :class:`LossFactorSpring` k (1 + i eta) and :class:`LossFactorBearing`;
* :mod:`.viscoelastic` -- :class:`ShearSheet` G(Omega, T) A / h, the paper's chains
  :class:`SleeveBearing` and :class:`VESupport` (Fig. 1), :func:`gep_stiffness` (Eq. (10));
* :mod:`.journal` -- :class:`JournalSpring` and :class:`JournalBearing` (the film physics stays
  in :mod:`rotorlib.journal`).

Every name is importable from ``rotorlib.supports`` as before the split.

Notebook: 04_support_models.ipynb
"""
from .base import (EYE2, Spring, _laplace_spin, _laplace_variable, _node_motion, _omega,  # noqa: F401
                   _spin, check_spring)
from .chain import ChainSupport
from .hysteretic import MAX_LOSS_FACTOR, LossFactorBearing, LossFactorSpring  # noqa: F401
from .journal import JournalBearing, JournalSpring
from .linear import LinearBearing, LinearSpring
from .viscoelastic import ShearSheet, SleeveBearing, VESupport, gep_stiffness, support_example

_check_spring = check_spring   # the name before the split (kept for code that imported it)

__all__ = ["ChainSupport", "JournalBearing", "JournalSpring", "LinearBearing", "LinearSpring", "LossFactorBearing",
           "LossFactorSpring", "ShearSheet", "SleeveBearing", "Spring", "VESupport", "check_spring", "gep_stiffness",
           "support_example"]
