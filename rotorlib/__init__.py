"""rotorlib: rotor dynamics on viscoelastic supports (Ribeiro, Pereira & Bavastri 2015).

Public API (SI units throughout: m, kg, N, s, rad/s, K); ``rotorlib.__all__`` lists it:

* materials: :class:`Material` and :data:`STEEL` (shafts, discs); :class:`FractionalMaterial`,
  :func:`load_table4` (viscoelastic sheets, Eq. 1-5); your own material from DMA data:
  :func:`read_dma_csv`, :func:`fit_fractional_material` (:class:`MaterialFit`), the five-parameter
  :class:`PritzMaterial`
* rotor model: :class:`ShaftSection`, :class:`Disc`, :class:`Rotor`; :func:`rotor_example`  (Sec. 3);
  the shaft element a Rotor is meshed with: the base :class:`ShaftElement`, the default
  :class:`TimoshenkoElement` (3-node)
* supports (:mod:`rotorlib.supports`): the base :class:`Spring` of every support element;
  :class:`LinearBearing`, :class:`SleeveBearing`, :class:`VESupport`,
  :class:`JournalBearing`, :class:`LossFactorBearing`, springs :class:`LinearSpring`,
  :class:`ShearSheet`, :class:`LossFactorSpring` k (1 + i eta)  (Eq. 6-10)
* system: :class:`RotorSystem` (adds the nodes its supports, unbalances and probes need),
  :class:`Unbalance`
* analyses: :func:`modal_analysis` (:class:`Modes`), :func:`campbell`, :func:`auxiliary_campbell`,
  :func:`natural_frequencies_fd` (Eq. 11-17); :func:`response_direct`,
  :func:`response_modal_dof`, :func:`response_gep_modal`, :class:`LowRankGEP`,
  :func:`transmissibility` (Eq. 18-36); orbits :func:`orbit` (:class:`Orbit`)
* stability: :func:`complex_modes` (exact complex modes of frequency-dependent systems, every
  eigenvalue in a region, with an argument-principle count), :class:`ComplexModes`,
  :func:`energy_balance`
* optimisation: :func:`hybrid_minimize` (Eq. 37-39)
* the paper's cases: :mod:`rotorlib.paper`

The names load on first use (PEP 562): ``import rotorlib`` imports only numpy and this file, and
``rotorlib.X`` / ``from rotorlib import X`` imports the submodule that defines X (and what that needs:
scipy.optimize for the optimiser and the material fit, scipy.interpolate for the time response, ...), so a
process pays only for what it uses. Submodules are attributes too (``rotorlib.units``);
``tests/test_import_cost.py`` checks that the package's import stays light.

Every public function rejects bad input with a ValueError (or a TypeError for a value of the
wrong kind) naming the parameter, its unit and the valid range (:mod:`rotorlib.checks`).

Examples
--------
>>> import rotorlib as rl
>>> system = rl.rotor_example()
>>> modes = rl.modal_analysis(system, spin=0.0, n_modes=2)
>>> modes.frequency_hz.round(1).tolist()                      # Hz
[56.2, 56.8]
"""
import sys as _sys
import types as _types
from typing import TYPE_CHECKING as _TYPE_CHECKING

if _TYPE_CHECKING:      # what type checkers and IDEs read; at run time the names load on first use (__getattr__)
    from .dma import read_dma_csv
    from .element import ShaftElement, TimoshenkoElement
    from .viscoelastic import FractionalMaterial, load_table4, material_example
    from .material_fit import MaterialFit, fit_fractional_material
    from .modal import Modes, auxiliary_campbell, campbell, crossings, modal_analysis, natural_frequencies_fd
    from .optimize import OptimizationResult, hybrid_minimize
    from .orbit import Orbit, orbit, orbit_points
    from .pritz import PritzMaterial
    from .response import (LowRankGEP, PrimarySystem, Response, response_direct, response_gep_modal,
                           response_modal_dof, transmissibility)
    from .rotor import Disc, Rotor, ShaftSection
    from .elastic import STEEL, Material
    from .stability import ComplexModes, complex_modes, energy_balance
    from .supports import (ChainSupport, JournalBearing, JournalSpring, LinearBearing, LinearSpring,
                           LossFactorBearing, LossFactorSpring, ShearSheet, SleeveBearing, Spring, VESupport,
                           gep_stiffness, support_example)
    from .system import RotorSystem, Unbalance, rotor_example
    from .time_response import TimeResponse, time_response

__version__ = "0.1.0"

#: the submodule that defines each exported name (``__getattr__`` imports it on the name's first use)
_HOME = {name: module for module, names in {
    "dma": ("read_dma_csv",),
    "element": ("ShaftElement", "TimoshenkoElement"),
    "viscoelastic": ("FractionalMaterial", "load_table4", "material_example"),
    "material_fit": ("MaterialFit", "fit_fractional_material"),
    "modal": ("Modes", "auxiliary_campbell", "campbell", "crossings", "modal_analysis", "natural_frequencies_fd"),
    "optimize": ("OptimizationResult", "hybrid_minimize"),
    "orbit": ("Orbit", "orbit", "orbit_points"),
    "pritz": ("PritzMaterial",),
    "response": ("LowRankGEP", "PrimarySystem", "Response", "response_direct", "response_gep_modal",
                 "response_modal_dof", "transmissibility"),
    "rotor": ("Disc", "Rotor", "ShaftSection"),
    "elastic": ("STEEL", "Material"),
    "stability": ("ComplexModes", "complex_modes", "energy_balance"),
    "supports": ("ChainSupport", "JournalBearing", "JournalSpring", "LinearBearing", "LinearSpring",
                 "LossFactorBearing", "LossFactorSpring", "ShearSheet", "SleeveBearing", "Spring", "VESupport",
                 "gep_stiffness", "support_example"),
    "system": ("RotorSystem", "Unbalance", "rotor_example"),
    "time_response": ("TimeResponse", "time_response"),
}.items() for name in names}

# ``rotorlib.orbit`` and ``rotorlib.time_response`` are functions that share their module's name: importing the
# submodule (``from rotorlib.orbit import ...`` anywhere) would make the import system set the package attribute to
# the module; the package's class below keeps the function there, as when every name was imported eagerly.
_FUNCTION_NAMED_LIKE_ITS_MODULE = frozenset(n for n, m in _HOME.items() if n == m)


class _Package(_types.ModuleType):
    """rotorlib's module type: a plain module that refuses to let a submodule replace a function of its name."""

    def __setattr__(self, name: str, value: object) -> None:
        if name in _FUNCTION_NAMED_LIKE_ITS_MODULE and isinstance(value, _types.ModuleType):
            return      # the submodule stays in sys.modules["rotorlib." + name]; the attribute is (or becomes) the function
        super().__setattr__(name, value)


_sys.modules[__name__].__class__ = _Package

if not _TYPE_CHECKING:      # hidden from mypy, which would otherwise type every unknown attribute as Any
    from rotorlib._lazy import module_getattr as _module_getattr
    __getattr__ = _module_getattr(__name__, _HOME, globals())

    def __dir__():
        return sorted(set(globals()) | set(__all__))


__all__ = [  # sorted (plain sorted(): upper case first); one name a line
    "ChainSupport",
    "ComplexModes",
    "Disc",
    "FractionalMaterial",
    "JournalBearing",
    "JournalSpring",
    "LinearBearing",
    "LinearSpring",
    "LossFactorBearing",
    "LossFactorSpring",
    "LowRankGEP",
    "Material",
    "MaterialFit",
    "Modes",
    "OptimizationResult",
    "Orbit",
    "PrimarySystem",
    "PritzMaterial",
    "Response",
    "Rotor",
    "RotorSystem",
    "STEEL",
    "ShaftElement",
    "ShaftSection",
    "ShearSheet",
    "SleeveBearing",
    "Spring",
    "TimeResponse",
    "TimoshenkoElement",
    "Unbalance",
    "VESupport",
    "auxiliary_campbell",
    "campbell",
    "complex_modes",
    "crossings",
    "energy_balance",
    "fit_fractional_material",
    "gep_stiffness",
    "hybrid_minimize",
    "load_table4",
    "material_example",
    "modal_analysis",
    "natural_frequencies_fd",
    "orbit",
    "orbit_points",
    "read_dma_csv",
    "response_direct",
    "response_gep_modal",
    "response_modal_dof",
    "rotor_example",
    "support_example",
    "time_response",
    "transmissibility",
]
