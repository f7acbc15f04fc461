"""FE meshes of the paper's rotors: Figs. 8 and 11 (drawn by :func:`rotorlib.plots.mesh.plot_rotor_mesh`).

Notebook: 03_rotor_model.ipynb
"""
from ...plots.mesh import plot_rotor_mesh
from .. import cases
from .registry import figure


def _case_mesh(case, title, ylim, figsize=(9.0, 4.2)):
    r = cases.rotor(case)
    return plot_rotor_mesh(r, cases.support_positions(case), cases.unbalances(case), cases.probe(case),
                           title=title, ylim=ylim, figsize=figsize)


@figure
def fig08_didactic_mesh():
    """Fig. 8: FE mesh of the didactic rotor, 8 quadratic elements (dimensions in m).

    Returns (fig, ax). Notebook: 03_rotor_model.ipynb
    """
    return _case_mesh("didactic", "Fig. 8  FE mesh, 8 quadratic elements (dimensions in m)", 0.3)


@figure
def fig11_commercial_mesh():
    """Fig. 11: FE mesh of the commercial rotor, 24 quadratic elements (dimensions in m).

    Returns (fig, ax). Notebook: 03_rotor_model.ipynb
    """
    return _case_mesh("commercial", "Fig. 11  FE mesh, 24 quadratic elements (dimensions in m)", 0.4,
                      figsize=(11.0, 4.6))
