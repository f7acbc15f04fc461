"""The workbook's figures, one function per figure: the paper's (Figs. 1-12), the stability figures
beyond it (13-14), the design for service and the explorer's. Each computes what it needs with the
paper defaults (:mod:`rotorlib.paper`), accepts precomputed data as keyword arguments, returns
``(fig, ax)`` and never shows. Drawing primitives live in :mod:`rotorlib.plots`.

Notebooks: 01_viscoelastic_material.ipynb ... 13_pareto_and_area.ipynb (each figure's docstring names its notebook)
"""
from .campbell import fig05a_campbell, fig05b_auxiliary_campbell, fig05c_campbell_3d  # noqa: F401
from .mesh import fig08_didactic_mesh, fig11_commercial_mesh  # noqa: F401
from .response import (fig07_dof_vs_gep, fig09_bearing_comparison, fig10_transmissibility,  # noqa: F401
                       fig12a_commercial_z, fig12b_commercial_x)
from .service import (service_band_sweep, service_pareto, service_price_of_robustness,  # noqa: F401
                      service_strain)
from .schematics import (fig01_viscoelastic_support, fig02_compound_system, fig03_support_equivalence,  # noqa: F401
                         fig04_beam_element, fig06_primary_vs_compound)
from .stability import (fig13a_stability_didactic, fig13b_stability_commercial, fig13c_campbell_commercial,  # noqa: F401
                        fig14a_campbell_damping, fig14b_root_locus_commercial)
