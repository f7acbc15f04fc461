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
from .supports import (ChainSupport, JournalBearing, JournalSpring, LinearBearing, LinearSpring, LossFactorBearing,
                       LossFactorSpring, ShearSheet, SleeveBearing, Spring, VESupport, gep_stiffness, support_example)
from .system import RotorSystem, Unbalance, rotor_example
from .time_response import TimeResponse, time_response

__version__ = "0.1.0"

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
