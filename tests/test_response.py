"""Unbalance response: DOF addition and GEP give the same answer (paper Section 5.1, Fig. 7),
the truncated GEP's accuracy, and forward whirl under unbalance.

Reference: ``response_direct`` -- the DOF-addition system, Eq. (6)-(9) and (25), solved
directly at every speed of the paper grid (didactic rotor, 1000 speeds, 15-15000 rpm,
probe at 0.4 m). Relative difference = max |q - q_ref| / max |q_ref| over the grid and
both directions.

Notebooks: 06_modal_response.ipynb, 07_gep_response.ipynb
"""
import numpy as np
import pytest

import rotorlib.paper as paper
from rotorlib.response import LowRankGEP, PrimarySystem, response_direct, response_gep_modal, response_modal_dof

PROBE = paper.probe("didactic")
KINDS = ["roller", "roller_sheet", "ve_opt", "ve_mid"]


@pytest.mark.parametrize("kind", KINDS)
def test_gep_all_modes_equals_dof_addition(kind, didactic_systems, didactic_direct, didactic_grid, relerr):
    g = response_gep_modal(didactic_systems[kind], didactic_grid, probe=PROBE)
    assert relerr(g.q, didactic_direct[kind].q) <= 1e-8


@pytest.mark.parametrize("kind", KINDS)
def test_low_rank_gep_equals_dof_addition(kind, didactic_systems, didactic_direct, didactic_grid, relerr):
    """Both LowRankGEP paths: the general r x r solve (.response) and the isotropic
    forward-whirl closed form (.solve_isotropic)."""
    s = didactic_systems[kind]
    lr = LowRankGEP(s, didactic_grid, probe=PROBE)
    ref = didactic_direct[kind].q
    assert relerr(lr.response().q, ref) <= 1e-9
    assert lr.forward_ok
    k = np.stack([sup.dynamic_stiffness(didactic_grid)[:, 0, 0] for _, sup in s.supports], axis=1)
    q, _ = lr.solve_isotropic(k)
    assert relerr(q, ref) <= 1e-9


@pytest.mark.parametrize("kind", ["roller", "ve_opt"])
def test_modal_dof_addition_equals_direct(kind, didactic_systems, didactic_grid, relerr):
    """The paper's modal route for DOF addition (Eq. 26-28), on every 25th speed."""
    s = didactic_systems[kind]
    w = didactic_grid[::25]
    a = response_modal_dof(s, w, probe=PROBE)
    b = response_direct(s, w, probe=PROBE)
    assert relerr(a.q, b.q) <= 1e-8


def test_primary_modes_are_biorthogonal(didactic_systems):
    """Psi^T Mhat Theta = I and Psi^T K Theta diagonal (Eq. 31-32) -- what makes Eq. (36) exact."""
    d_mass, d_stiff = PrimarySystem(didactic_systems["ve_opt"]).biorthogonality_defect()
    assert d_mass < 1e-9 and d_stiff < 1e-9


# --------------------------------------------------------------------- truncated GEP accuracy
TRUNCATION = (8, 16, 24, 48)


@pytest.mark.parametrize("kind", ["roller_sheet", "ve_opt"])
def test_truncated_gep_accuracy(kind, didactic_systems, didactic_direct, didactic_grid, relerr):
    """Truncating the primary system's modal basis (Eq. 36 with n_modes < n). Measured, not
    pinned: the error falls as modes are added and vanishes with all of them, but it converges
    slowly -- keeping every mode up to twice the top speed (``max_frequency``) still leaves
    an error of 10-30 % of the peak amplitude, because the support's local flexibility is
    carried by high modes of the primary system (k_ref on the support DOFs). Loose bounds
    only; the table is printed (run with -s) and given in the validation report."""
    s = didactic_systems[kind]
    ref = didactic_direct[kind]
    prim = PrimarySystem(s, reference_stiffness=1e7 * (1 + 0.2j))
    lam = prim.modes()[0]
    rows = []
    errs = []
    for k in TRUNCATION:
        g = response_gep_modal(s, didactic_grid, probe=PROBE, n_modes=k, primary=prim)
        e = relerr(g.q, ref.q)
        peak = np.max(g.amplitude) / np.max(ref.amplitude) - 1
        errs.append(e)
        rows.append(f"  n_modes={k:3d} (up to {np.sqrt(abs(lam[k - 1])) / (2 * np.pi):8.0f} Hz): "
                    f"max rel. error {e:.2e}, peak error {peak:+.2e}")
    for fac in (2, 10):
        g = response_gep_modal(s, didactic_grid, probe=PROBE, max_frequency=fac * didactic_grid[-1], primary=prim)
        rows.append(f"  max_frequency={fac:2d} x top speed: max rel. error {relerr(g.q, ref.q):.2e}")
    print(f"\ntruncated GEP, didactic {kind}:\n" + "\n".join(rows))
    errs = np.array(errs)
    assert np.all(np.diff(errs) < 0), errs          # more modes, smaller error
    assert errs[0] > 1e-2                            # truncation genuinely costs accuracy ...
    assert errs[-1] < 1e-2                           # ... and 48 of 68 modes bring it under 1 %
    # all modes: exact (on every 10th speed: each speed is solved on its own, and test_gep_all_modes_equals_dof_addition
    # checks the whole grid with the default reference stiffness; all 68 modes cost as much as the rows above)
    full = response_gep_modal(s, didactic_grid[::10], probe=PROBE, primary=prim)
    assert relerr(full.q, ref.q[::10]) < 1e-8


# -------------------------------------------------------------------------- forward whirl
@pytest.mark.parametrize("kind", ["roller", "ve_opt"])
def test_unbalance_excites_forward_whirl_only(kind, didactic_systems, didactic_grid):
    """Axisymmetric rotor on isotropic supports: the unbalance load is pure forward whirl
    (F_u = -i F_w), so is the response at every node: u = -i w and, with theta = dw/dy,
    psi = -du/dy, also psi = i theta."""
    s = didactic_systems[kind]
    w = didactic_grid[::10]
    q = response_direct(s, w).q                                   # all rotor DOFs
    u, ww, th, ps = q[:, 0::4], q[:, 1::4], q[:, 2::4], q[:, 3::4]
    scale = np.abs(ww).max()
    assert np.abs(u + 1j * ww).max() <= 1e-9 * scale
    assert np.abs(ps - 1j * th).max() <= 1e-9 * np.abs(th).max()


def test_anisotropic_journal_bearing_is_not_pure_forward():
    """Control: with cross-coupled, anisotropic journal bearings the backward component is
    visible, so the forward-only check above can fail."""
    s = paper.system("commercial", "journal")
    w = paper.speed_grid("commercial")[::100]
    q = response_direct(s, w).q
    u, ww = q[:, 0::4], q[:, 1::4]
    assert np.abs(u + 1j * ww).max() > 0.05 * np.abs(ww).max()
