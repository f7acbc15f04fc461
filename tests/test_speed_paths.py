"""The fast paths give today's answers: banded direct response and shift-invert modes vs dense.

* ``response_direct(method="banded")`` relabels the DOF-addition system (each support's
  internal DOFs next to its node) and solves it with a banded LU; ``method="dense"`` is the
  dense batched LU of ``RotorSystem.composed_matrices`` -- two independent assemblies of
  Eq. (6)-(9), (25). They must agree to rounding (1e-9 of the peak) on supports with
  internal masses, anisotropic speed-dependent journal bearings, and internal-DOF outputs.
* ``modal_analysis(method="shift-invert")`` (block Krylov on the shift-inverted state-space
  pencil) against the dense eig of the state matrix: frequencies, damping, whirl labels and
  shapes, on a general rotor, degenerate pairs (isotropic, zero spin), a free-free rotor
  (zero eigenvalues), an unstable journal-bearing rotor, complex (viscoelastic) stiffness,
  the min_frequency filter and heavily damped modes (which must send it to dense).
* ``campbell(track=True)``: on a rotor whose forward and backward branches cross, each
  column keeps one whirl direction and a monotonic frequency; sorted columns (track=False)
  swap -- the control that shows the check can fail.
* ``rotorlib.bench.general`` runs end to end on a small rotor (no timing asserted).

Notebooks: 05_campbell.ipynb, 06_modal_response.ipynb
"""
import numpy as np
import pytest

import rotorlib.modal as modal
import rotorlib.paper as paper
from rotorlib.modal import campbell, mac, modal_analysis
from rotorlib.bench import general as bench_general
from rotorlib.response import BandedLayout, response_direct
from rotorlib.rotor import Disc, Rotor, ShaftSection
from rotorlib.supports import LinearBearing, support_example
from rotorlib.system import RotorSystem, Unbalance

# one xdist worker runs this module's tests one after another (`--dist loadgroup`), so that the module's shared
# fixtures and caches are computed once in the full run rather than once per worker or per interleaving
pytestmark = pytest.mark.xdist_group("test_speed_paths")

RESPONSE_RTOL = 1e-9     # of the peak amplitude; banded and dense LU are both backward stable
FREQ_RTOL = 1e-9         # eigenvalues, relative


def relmax(a, b):
    return float(np.max(np.abs(a - b)) / np.max(np.abs(b)))


MEMO_DOFS = 300   #: systems of this many DOFs or more (the 324-DOF general rotor) share their dense eig


def _memo_dense(solver):
    """``modal._modes_dense`` remembered per (M, C, K, min_frequency): the dense eig of the same matrices is
    computed once in this module (a 648-state one costs ~1.3 s), so a test that runs the shift-invert path
    (which may hand over to dense) and then the dense reference pays for one eig, not two. LAPACK gives the
    same bits for the same matrices, so this changes no answer; copies are returned (callers may not share)."""
    memo = {}

    def dense(M, C, K, min_frequency):
        if M.shape[0] < MEMO_DOFS:                    # small systems: an independent eig at every call
            return solver(M, C, K, min_frequency)
        key = (M.shape, M.tobytes(), C.tobytes(), K.tobytes(), float(min_frequency))
        if key not in memo:
            memo[key] = solver(M, C, K, min_frequency)
        lam, vec, n_rigid = memo[key]
        return lam.copy(), vec.copy(), n_rigid
    return dense


@pytest.fixture(scope="module", autouse=True)
def _dense_once():
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(modal, "_modes_dense", _memo_dense(modal._modes_dense))
        yield


@pytest.fixture(scope="module")
def general():
    """rotorlib.bench.general's 324-DOF rotor (two discs, one isotropic and one anisotropic bearing)."""
    return bench_general.general_system()


@pytest.fixture(scope="module")
def small_general():
    return bench_general.general_system(n_elements=16)


@pytest.fixture(scope="module")
def two_ve_supports():
    """Supports with internal masses at both shaft ends (first and last node) and mid-span."""
    r = Rotor([ShaftSection(0.8, 0.04)], [Disc(0.4, 0.2, 0.03)], n_elements=10)
    sup = [(0.0, support_example("ve")), (0.4 + 0.0, support_example("sleeve")), (0.8, support_example("ve"))]
    return RotorSystem(r, sup, [Unbalance(0.4, 2e-5)])


# ------------------------------------------------------------------ banded layout and response
def test_layout_is_a_permutation_and_keeps_the_band(two_ve_supports):
    s = two_ve_supports
    lay = BandedLayout(s)
    assert sorted(lay.order) == list(range(s.n_composed))
    assert np.array_equal(lay.order[lay.position], np.arange(s.n_composed))
    # 3-node elements: 11; a support with 2 internal masses adds 4 DOFs inside the band
    assert lay.bandwidth == 11 + 4
    assert BandedLayout(RotorSystem(s.rotor, [])).bandwidth == 11
    Mc, Gc, Kc = s.composed_matrices(np.array([300.0]))
    P = np.ix_(lay.order, lay.order)
    i, j = np.nonzero(np.abs(Kc[0][P]) + np.abs(Mc[P]) + np.abs(Gc[P]))
    assert np.max(np.abs(i - j)) <= lay.bandwidth
    # the appended order (composed_matrices') is not banded: the permutation is needed
    i, j = np.nonzero(np.abs(Kc[0]))
    assert np.max(np.abs(i - j)) > 3 * lay.bandwidth


def test_band_storage_round_trip(two_ve_supports):
    """dynamic_band at one speed equals composed_matrices' Z = K_c - w^2 (M_c - i G_c), permuted."""
    s = two_ve_supports
    lay = BandedLayout(s)
    w = np.array([123.0, 987.0])
    Zb = lay.dynamic_band(w)
    Mc, Gc, Kc = s.composed_matrices(w)
    b = lay.bandwidth
    for f in range(len(w)):
        Z = (Kc[f] - w[f] ** 2 * (Mc - 1j * Gc))[np.ix_(lay.order, lay.order)]
        ab = Zb[f].T                                 # (rows, N) LAPACK storage
        back = np.zeros_like(Z)
        for k in range(-b, b + 1):
            idx = np.arange(max(0, -k), min(len(Z), len(Z) - k))
            back[idx, idx + k] = ab[2 * b - k, idx + k]
        assert np.max(np.abs(back - Z)) <= 1e-12 * np.max(np.abs(Z))


@pytest.mark.parametrize("case", ["general", "two_ve", "didactic_ve", "commercial_journal", "commercial_ve"])
def test_banded_response_equals_dense(case, request):
    systems = {
        # 40 speeds over the same 10-3000 rad/s (both lowest bending pairs): the dense batched LU of the 324-DOF
        # rotor is what costs (~17 ms a speed); the banded path is the same code at every speed
        "general": lambda: (request.getfixturevalue("general"), np.linspace(10.0, 3000.0, 40)),
        "two_ve": lambda: (request.getfixturevalue("two_ve_supports"), np.linspace(10.0, 4000.0, 150)),
        "didactic_ve": lambda: (paper.system("didactic", "ve", design=(5e-3, 5e-3, 5.0)),
                                paper.speed_grid("didactic")[::5]),
        # every 10th speed of the commercial grid (100 speeds over 10-10000 rpm): the dense LU is what costs
        "commercial_journal": lambda: (paper.system("commercial", "journal"), paper.speed_grid("commercial")[::10]),
        "commercial_ve": lambda: (paper.system("commercial", "ve", design=(5e-3, 5e-3, 5.0)),
                                  paper.speed_grid("commercial")[::10]),
    }
    s, w = systems[case]()
    dofs = np.arange(s.n_composed)                  # every DOF, internal masses included
    a = response_direct(s, w, dofs=dofs)
    b = response_direct(s, w, dofs=dofs, method="dense")
    assert a.q.shape == b.q.shape == (len(w), s.n_composed)
    assert relmax(a.q, b.q) <= RESPONSE_RTOL
    # the probe outputs select the same columns
    pa = response_direct(s, w, probe=float(s.rotor.nodes[2]))
    assert np.array_equal(pa.q, a.q[:, pa.dofs])


def test_banded_response_rejects_unknown_method(small_general):
    with pytest.raises(ValueError, match="method must be 'banded' or 'dense'"):
        response_direct(small_general, [100.0], method="sparse")


# ------------------------------------------------------------------ shift-invert modes
def assert_same_modes(a, b, rtol=FREQ_RTOL, shapes=True):
    assert len(a.eigenvalues) == len(b.eigenvalues)
    np.testing.assert_allclose(a.eigenvalues.imag, b.eigenvalues.imag, rtol=rtol)
    np.testing.assert_allclose(a.eigenvalues.real, b.eigenvalues.real, rtol=1e3 * rtol,
                               atol=rtol * np.abs(b.eigenvalues).max())
    np.testing.assert_allclose(a.damping_ratio, b.damping_ratio, atol=1e3 * rtol)
    if shapes:
        assert a.whirl == b.whirl
        np.testing.assert_allclose(np.diag(mac(a.shapes, b.shapes)), 1.0, atol=1e-6)


def _first(m, k):
    """The first k modes of a Modes result."""
    return modal.Modes(m.spin, m.eigenvalues[:k], m.shapes[:, :k], m.whirl[:k], n_rigid=m.n_rigid)


@pytest.fixture(scope="module")
def dense_general(general):
    """dense_general(spin): the 12 lowest dense modes of the general rotor, computed once per spin (a 648-state
    dense eig is ~1-2 s; the parametrisations below differ only in how many of them they compare)."""
    cache = {}

    def get(spin):
        if spin not in cache:
            cache[spin] = modal_analysis(general, spin, n_modes=12, method="dense")
        return cache[spin]
    return get


def test_first_k_dense_modes_are_the_dense_k_modes(general, dense_general):
    """What the cache above relies on: the first k of the 12 dense modes are modal_analysis(n_modes=k) (the basis of a
    degenerate pair cut by k is completed before the cut, so truncating later gives the same modes); at rest, where
    the pairs are double, and spinning. (The eig itself is shared, _dense_once: what is compared is modal_analysis'
    sorting, cluster completion, whirl basis and truncation of one and the same spectrum.)"""
    for spin, k in ((0.0, 1), (300.0, 6)):
        b = modal_analysis(general, spin, n_modes=k, method="dense")
        c = _first(dense_general(spin), k)
        np.testing.assert_array_equal(b.eigenvalues, c.eigenvalues)
        assert b.whirl == c.whirl
        np.testing.assert_allclose(np.abs(np.diag(mac(b.shapes, c.shapes))), 1.0, atol=1e-9)


@pytest.mark.parametrize("spin", [0.0, 300.0, 1500.0])
@pytest.mark.parametrize("k", [1, 6, 12])
def test_shift_invert_equals_dense_general(general, dense_general, spin, k):
    a = modal_analysis(general, spin, n_modes=k, method="shift-invert")
    assert modal._LAST["method"] == "shift-invert"
    b = _first(dense_general(spin), k)
    assert_same_modes(a, b, shapes=spin > 0)     # at zero spin planar modes have no whirl sense


def test_auto_uses_shift_invert_on_the_general_rotor(small_general):
    """method='auto': shift-invert when n_modes is given and the state space is larger than AUTO_SHIFT_INVERT
    (the general rotor on 16 elements, 2 N = 264; the 324-DOF one takes the same branch), dense for every mode
    or below the threshold."""
    assert 2 * small_general.n > modal.AUTO_SHIFT_INVERT
    modal_analysis(small_general, 100.0, n_modes=6)
    assert modal._LAST["method"] == "shift-invert"
    modal_analysis(small_general, 100.0)         # every mode: dense
    assert modal._LAST["method"] == "dense"
    tiny = bench_general.general_system(n_elements=5)
    assert 2 * tiny.n <= modal.AUTO_SHIFT_INVERT
    modal_analysis(tiny, 100.0, n_modes=6)       # a small state space: dense
    assert modal._LAST["method"] == "dense"


def test_degenerate_pairs_are_both_found(small_general):
    """Isotropic bearings at zero spin: every frequency is double (x and z planes). The block
    Krylov space finds both copies; the shapes span the same planes as dense's. (The general rotor on
    16 elements: 132 DOFs, the same lowest pairs as on 40 elements; dense eig of the 324-DOF one costs 15 times more.)"""
    r = small_general.rotor
    iso = RotorSystem(r, [(0.05, LinearBearing(2e7)), (0.95, LinearBearing(2e7))])
    a = modal_analysis(iso, 0.0, n_modes=6, method="shift-invert")
    assert modal._LAST["method"] == "shift-invert"
    b = modal_analysis(iso, 0.0, n_modes=6, method="dense")
    assert_same_modes(a, b, shapes=False)
    f = a.frequency_hz
    np.testing.assert_allclose(f[0::2], f[1::2], rtol=1e-9)          # three double pairs
    for p in range(3):                                               # same 2-D eigenspaces
        A, B = a.shapes[:, 2 * p:2 * p + 2], b.shapes[:, 2 * p:2 * p + 2]
        Qa, Qb = np.linalg.qr(A)[0], np.linalg.qr(B)[0]
        assert np.linalg.svd(Qa.conj().T @ Qb, compute_uv=False).min() > 1 - 1e-8


@pytest.mark.parametrize("spin", [0.0, 500.0])
def test_free_free_rotor(small_general, spin):
    """No supports: eight zero eigenvalues (rigid body). The shift stays off them; the flexible
    modes (and, spinning, the gyroscopic conical rigid mode) agree with dense. min_frequency =
    1 rad/s drops the rigid-body eigenvalues, which dense returns with rounding noise of
    ~1e-2 rad/s in their imaginary part (it would list them as 'modes'). (The general rotor on
    16 elements: the same rigid-body count, hand-over to dense and modes as on 40 elements, at a
    fifteenth of the cost of the 648-state dense eig.)"""
    ff = RotorSystem(small_general.rotor, [])
    a = modal_analysis(ff, spin, n_modes=6, min_frequency=1.0, method="shift-invert")
    assert modal._LAST["method"] == "dense" and modal._LAST["doubt"] == "rigid-body mode"   # counted by dense
    assert a.n_rigid == (4 if spin == 0 else 3)
    b = modal_analysis(ff, spin, n_modes=6, min_frequency=1.0, method="dense")
    assert_same_modes(a, b, rtol=1e-7, shapes=spin > 0)
    if spin > 0:   # forward conical rigid mode at ~ (Ip / Id) spin, far below the first bending mode
        assert a.whirl[0] == "forward" and a.frequency_hz[0] < 0.2 * a.frequency_hz[1]


def test_min_frequency_filter(small_general):
    a = modal_analysis(small_general, 300.0, n_modes=6, min_frequency=2000.0, method="shift-invert")
    assert modal._LAST["method"] == "shift-invert"
    b = modal_analysis(small_general, 300.0, n_modes=6, min_frequency=2000.0, method="dense")
    assert a.damped_frequency.min() > 2000.0
    assert_same_modes(a, b)


def test_unstable_journal_rotor():
    """Commercial rotor on short journal bearings at 12000 rpm (above the film's stability onset):
    a forward mode is unstable (negative log decrement); shift-invert finds the same 10 modes."""
    s = paper.system("commercial", "journal")
    a = modal_analysis(s, 12000 * np.pi / 30, n_modes=10, method="shift-invert")
    assert modal._LAST["method"] == "shift-invert"
    b = modal_analysis(s, 12000 * np.pi / 30, n_modes=10, method="dense")
    assert_same_modes(a, b)
    assert np.any(b.log_dec < 0)


@pytest.mark.parametrize("trial", [200.0, 1500.0])
def test_complex_stiffness_at_a_trial_frequency(trial):
    """Viscoelastic supports (complex K_c at a trial frequency, internal masses): complex arithmetic."""
    s = paper.system("commercial", "ve", design=(5e-3, 5e-3, 5.0))
    a = modal_analysis(s, 300.0, trial_omega=trial, n_modes=8, method="shift-invert")
    assert modal._LAST["method"] == "shift-invert"
    b = modal_analysis(s, 300.0, trial_omega=trial, n_modes=8, method="dense")
    assert_same_modes(a, b)


def test_heavily_damped_modes_go_to_dense(small_general):
    """Big bearing dampers make overdamped pairs that gyroscopic coupling gives a tiny genuine
    wd; some sit far from the shift (|Re s| ~ 1e6 1/s) where no Krylov radius reaches. The
    shift-invert run sees heavily damped modes near the shift and hands over to dense, so the
    answer is dense's exactly (control: the list does contain modes with zeta ~ 1). (The general
    rotor on 16 elements, 2 N = 264 > AUTO_SHIFT_INVERT: the same dampers, the same hand-over.)"""
    od = RotorSystem(small_general.rotor, [(0.05, LinearBearing(2e7, cxx=2e5)), (0.95, LinearBearing(2e7, cxx=5e5))])
    a = modal_analysis(od, 300.0, n_modes=6, method="shift-invert")
    assert modal._LAST["method"] == "dense" and "doubt" in modal._LAST
    b = modal_analysis(od, 300.0, n_modes=6, method="dense")
    np.testing.assert_array_equal(a.eigenvalues, b.eigenvalues)
    assert np.any(b.damping_ratio > 0.999)


def test_shift_invert_needs_n_modes(general):
    with pytest.raises(ValueError, match="n_modes"):
        modal_analysis(general, 0.0, method="shift-invert")
    with pytest.raises(ValueError, match="method must be one of"):
        modal_analysis(general, 0.0, n_modes=2, method="arpack")


# ------------------------------------------------------------------ Campbell tracking
@pytest.fixture(scope="module")
def crossing_rotor():
    """Overhung disc (Friswell et al. 2010, Example 5.9.9 geometry): the backward branch from
    the 132 Hz pair falls onto the forward branch from the 100 Hz pair, crossing near
    1500 rad/s (about 101 Hz)."""
    E, G, rho = 211e9, 81.2e9, 7810.0
    shaft = ShaftSection(1.5, 0.05, E=E, poisson=E / (2 * G) - 1, density=rho)
    r = Rotor([shaft], [Disc(1.5, 0.35, 0.07, rho, inner_diameter=0.05)], n_elements=12, nodes_at=[1.0])
    return RotorSystem(r, [(0.0, LinearBearing(1e7)), (1.0, LinearBearing(1e7))])


SPINS = np.linspace(200.0, 4000.0, 20)


def _read_only(*arrays):
    for a in arrays:
        a.setflags(write=False)
    return arrays


@pytest.fixture(scope="module")
def sorted_campbell(crossing_rotor):
    """campbell(crossing_rotor, SPINS, n_modes=6, track=False), computed once (read-only arrays)."""
    return _read_only(*campbell(crossing_rotor, SPINS, n_modes=6, track=False))


@pytest.fixture(scope="module")
def tracked_campbell(crossing_rotor):
    """campbell(crossing_rotor, SPINS, n_modes=6, track=True), computed once (read-only arrays)."""
    return _read_only(*campbell(crossing_rotor, SPINS, n_modes=6, track=True))


def test_sorted_campbell_swaps_branches_at_the_crossing(sorted_campbell):
    """Control: with columns sorted by frequency, some column changes whirl direction."""
    _, wh = sorted_campbell
    changes = [len(set(wh[:, j])) > 1 for j in range(6)]
    assert sum(changes) == 2, wh


def test_tracked_campbell_keeps_branches(tracked_campbell, sorted_campbell):
    f, wh = tracked_campbell
    f_sorted, _ = sorted_campbell
    for j in range(6):
        assert len(set(wh[:, j])) == 1, (j, wh[:, j])                   # one whirl per column
        d = np.diff(f[:, j])
        assert np.all(d > 0) if wh[0, j] == "forward" else np.all(d < 0), (j, f[:, j])
    # the same frequencies at every spin, only assigned to branches
    np.testing.assert_allclose(np.sort(f, axis=1), f_sorted, rtol=1e-9)   # warm-started spins: backward error 1e-12
    # the columns that swap when sorted really cross: their order flips along the spins
    j3, j4 = 3, 4
    assert (f[0, j3] - f[0, j4]) * (f[-1, j3] - f[-1, j4]) < 0


def test_tracking_from_rest_orders_double_modes_by_the_next_spin(crossing_rotor, tracked_campbell):
    """Starting at zero spin, each pair is a double mode with an arbitrary basis: the pair's two
    columns are assigned by frequency at the next spin (backward below forward), then tracked."""
    spins = np.concatenate([[0.0], SPINS])
    f, wh = campbell(crossing_rotor, spins, n_modes=6, track=True)
    np.testing.assert_allclose(f[0, 0::2], f[0, 1::2], rtol=1e-8)     # three double modes at rest
    for j in range(6):
        assert len(set(wh[1:, j])) == 1, (j, wh[:, j])
    assert np.all(f[1, 0::2] < f[1, 1::2])                            # lower column = lower at spin 1
    np.testing.assert_allclose(f[1:], tracked_campbell[0], rtol=1e-9)   # warm-started spins


def test_campbell_dense_and_shift_invert_agree(general):
    spins = np.linspace(0.0, 1500.0, 6)
    fa, wa = campbell(general, spins, n_modes=6, method="shift-invert")
    fb, wb = campbell(general, spins, n_modes=6, method="dense")
    np.testing.assert_allclose(fa, fb, rtol=FREQ_RTOL)
    assert (wa[1:] == wb[1:]).all()


# ------------------------------------------------------------------ the bench runs
def test_bench_general_runs_on_a_small_rotor():
    res = bench_general.run_general(runs=1, n_elements=8, n_speeds=20, n_spins=3, n_modes=2, import_runs=0)
    assert set(res["tasks"]) == {"response", "modal", "campbell", "campbell_coarse"}
    for k in ("campbell", "campbell_coarse"):                        # warm start = exact tracked solve
        assert res["tasks"][k]["accuracy"]["max_rel_diff_warm_vs_exact_tracked"] < 1e-9
    for v in res["tasks"].values():
        assert v["today"]["median_s"] > 0 and v["new"]["median_s"] > 0 and np.isfinite(v["ratio"])
    assert res["tasks"]["response"]["accuracy"]["max_rel_diff"] < 1e-9
    assert res["tasks"]["response"]["new"]["peak_memory_bytes"] > 0
    text = bench_general.format_general(res)
    assert "unbalance response" in text and "| today / new |" in text


@pytest.mark.parametrize("case", ["didactic", "commercial"])
def test_in_place_peak_equals_the_plain_closed_form(case):
    """SupportObjective._peak_fast (in place, one shared division) against the plain expression of
    its docstring, for one design, a population and a (P, nT, nf) band evaluation."""
    from rotorlib.paper import design, results
    f = results.objective(case)
    F = f._fast

    def plain(h1, h2, m, GA):
        k1, k2 = GA * (1.0 / h1), GA * (1.0 / h2)
        sp = f.kb - f._kb2 / (f._a0 + k1 - k1 * k1 / (k1 + k2 - f.w2 * m)) - f.solver.k_ref
        sp = sp[..., None, :]
        q = F["h0"] - sp * (F["A"] + sp * F["B"]) / (1.0 + sp * (F["t"] + sp * F["d"]))
        return np.sqrt(np.max(q.real ** 2 + q.imag ** 2, axis=(-2, -1)))

    rng = np.random.default_rng(7)
    b = f.bounds
    X = b[:, :1] + (b[:, 1:] - b[:, :1]) * rng.random((3, 5))
    x = X[:, 0]
    assert f._peak_fast(*x, f.GA) == pytest.approx(plain(*x, f.GA), rel=1e-12)
    P = (X[0][:, None], X[1][:, None], X[2][:, None])
    np.testing.assert_allclose(f._peak_fast(*P, f.GA), plain(*P, f.GA), rtol=1e-12)
    GA = design.band_objective(case).GA[None]                                  # (1, nT, nf)
    P3 = (X[0][:, None, None], X[1][:, None, None], X[2][:, None, None])
    np.testing.assert_allclose(f._peak_fast(*P3, GA), plain(*P3, GA), rtol=1e-12)


@pytest.mark.parametrize("case", ["didactic", "commercial"])
def test_kernel_per_output_path_equals_the_broadcast_path_bit_for_bit(case):
    """SupportObjective._kernel takes grid arrays (o, nf) one output at a time and window arrays
    (P, o, w) with a broadcast over the outputs: the same operations on the same numbers, so the
    same bits (peaks and peak indices), here on every grid speed of each design as a 'window'."""
    from rotorlib.paper import design, results
    f = results.objective(case)
    rng = np.random.default_rng(11)
    b = f.bounds
    X = b[:, :1] + (b[:, 1:] - b[:, :1]) * rng.random((3, 6))
    GA = design.band_objective(case).GA_at(np.linspace(275.0, 320.0, X.shape[1]))      # (P, nf) N
    grid = f._grid_arrays()[:-1]
    P = X.shape[1]
    windows = tuple(np.ascontiguousarray(np.broadcast_to(a, (P,) + a.shape)) for a in grid)   # (P, nf), (P, o, nf)
    h = (X[0][:, None], X[1][:, None], X[2][:, None])
    assert windows[6].ndim == 3 and grid[6].ndim == 2
    for arg in (False, True):
        a = f._kernel(grid, *h, GA, arg)
        w = f._kernel(windows, *h, GA, arg)
        for u, v in zip(*((a, w) if arg else ((a,), (w,)))):
            assert u.shape == v.shape and u.tobytes() == v.tobytes()
