"""Symbolic derivations and analytic references used by notebooks 01, 02, 04 and 05.

Sympy re-derives what rotorlib implements numerically, so the notebooks can compare:

* the loss-factor peak of the fractional model (Eq. 5):      :func:`loss_factor_peak`
* the element stiffness of the quadratic Timoshenko element, bending and shear terms, with
  exact and 2-point (reduced) integration:                     :func:`timoshenko_plane_stiffness`
* Eq. (10) from Newton's law on the three nodes of Fig. 3:   :func:`gep_from_newton`

and two numerical references:

* the exact pinned-pinned Timoshenko beam frequencies:       :func:`timoshenko_pinned_exact`
  and the FE counterpart on a :class:`rotorlib.rotor.Rotor`:  :func:`fe_pinned_frequencies`
* the state-space eigenproblem of Eq. (13)-(17) with left and right eigenvectors:
  :func:`state_space_modes`.

Notebooks: 01_viscoelastic_material.ipynb, 02_timoshenko_element.ipynb,
04_support_models.ipynb, 05_campbell.ipynb
"""
import numpy as np
import scipy.linalg as sla

from . import checks
from .element import PS, TH, U, W


# ====================================================================== Eq. (5): loss-factor peak
def loss_factor_peak():
    """Loss factor of Eq. (5) as a function of r = |x|, x = b1 (i Omega_r)^beta, and its maximum.

    With x = r e^{i beta pi/2}:  eta(r) = (G1 - G0) r s / (G0 + (G0 + G1) r c + G1 r^2),
    s = sin(beta pi/2), c = cos(beta pi/2); d eta / dr = 0 gives r = sqrt(G0/G1).

    Returns
    -------
    dict with sympy objects: symbols (G0, G1, r, beta), 'eta' (eta(r)), 'r_peak' (the positive
    root of d eta/dr), 'eta_max' (eta at r_peak, its denominator reduced by sin^2 + cos^2 = 1),
    'omega_r_peak' (reduced frequency [rad/s] of the peak, with symbol b1).

    Notebook: 01_viscoelastic_material.ipynb
    """
    import sympy as sp
    G0, G1, r, b1, beta = sp.symbols("G_0 G_1 r b_1 beta", positive=True)
    x = r * sp.exp(sp.I * beta * sp.pi / 2)
    G = (G0 + G1 * x) / (1 + x)
    num = sp.expand(sp.expand_complex((G0 + G1 * x) * sp.conjugate(1 + x)))
    s, c = sp.sin(beta * sp.pi / 2), sp.cos(beta * sp.pi / 2)

    def pythagoras(e):                       # sin^2 + cos^2 = 1, then expanded (what simplify found, far cheaper)
        return sp.expand(sp.expand(e).subs(s ** 2, 1 - c ** 2))
    eta = sp.factor_terms(sp.im(num)) / pythagoras(sp.re(num))
    crit = sp.solve(sp.Eq(sp.numer(sp.together(sp.diff(eta, r))), 0), r)
    r_peak = [c_ for c_ in crit if c_.is_positive is not False][0]
    e_peak = eta.subs(r, r_peak)
    eta_max = sp.factor_terms(sp.numer(e_peak)) / pythagoras(sp.denom(e_peak))
    omega_peak = (r_peak / b1) ** (1 / beta)
    return dict(G0=G0, G1=G1, r=r, b1=b1, beta=beta, G=G, eta=eta, r_peak=r_peak, eta_max=eta_max,
                omega_r_peak=omega_peak)


# ====================================================================== Sec. 3: element stiffness
PLANE_DOFS = {"w": (W, TH), "u": (U, PS)}   #: (translation, rotation) offsets of each bending plane


def plane_dof_indices(plane="w"):
    """Indices of one bending plane's 6 DOFs in the 12x12 element matrix.

    plane 'w': [w1, th1, w2, th2, w3, th3]; plane 'u': [u1, ps1, u2, ps2, u3, ps3].
    """
    a, b = PLANE_DOFS[plane]
    return np.array([4 * k + o for k in range(3) for o in (a, b)])


def timoshenko_plane_stiffness(shear_points=None, plane="w"):
    """Symbolic 6x6 stiffness of one bending plane of the 3-node quadratic Timoshenko element.

    U = 1/2 int EI th'^2 + kappa G A (w' - th)^2 dy        (plane 'w')
    U = 1/2 int EI ps'^2 + kappa G A (u' + ps)^2 dy        (plane 'u')
    with the quadratic shape functions of Fig. 4 for both fields. The bending term is
    integrated exactly (its integrand is quadratic in xi); the shear term exactly
    (``shear_points=None``) or with an n-point Gauss rule (2: the reduced integration of
    rotorlib, 3: exact as well).

    Returns
    -------
    (K, (L, EI, kGA)) : sympy Matrix 6x6 on :func:`plane_dof_indices` order, and its symbols
    (``kGA`` is one symbol, typeset kappa G A in LaTeX).

    Notebook: 02_timoshenko_element.ipynb
    """
    import sympy as sp
    xi = sp.symbols("xi", real=True)
    L, EI = sp.symbols("L_e EI", positive=True)
    kGA = sp.Symbol(r"\kappa G A", positive=True)   # one symbol, typeset as kappa G A
    N = sp.Matrix([xi * (xi - 1) / 2, 1 - xi ** 2, xi * (xi + 1) / 2])
    dN = N.diff(xi) * 2 / L                  # d/dy = (2/L) d/dxi
    jac = L / 2
    sign = -1 if plane == "w" else 1         # gamma = w' - th  or  u' + ps
    Bt = sp.zeros(1, 6)                      # translation field
    Br = sp.zeros(1, 6)                      # rotation field
    Bt_d = sp.zeros(1, 6)
    Br_d = sp.zeros(1, 6)
    for k in range(3):
        Bt[2 * k], Br[2 * k + 1] = N[k], N[k]
        Bt_d[2 * k], Br_d[2 * k + 1] = dN[k], dN[k]
    gam = Bt_d + sign * Br
    bend = (Br_d.T * Br_d).applyfunc(lambda e: integrate_polynomial(e * jac, xi))
    if shear_points is None:
        shear = (gam.T * gam).applyfunc(lambda e: integrate_polynomial(e * jac, xi))
    else:
        n = int(shear_points)
        pts, wts = np.polynomial.legendre.leggauss(n)
        # exact Gauss points for 1, 2, 3 points
        exact = {1: ([0], [2]), 2: ([-1 / sp.sqrt(3), 1 / sp.sqrt(3)], [1, 1]),
                 3: ([-sp.sqrt(sp.Rational(3, 5)), 0, sp.sqrt(sp.Rational(3, 5))],
                     [sp.Rational(5, 9), sp.Rational(8, 9), sp.Rational(5, 9)])}
        pts, wts = exact.get(n, (pts, wts))
        integrand = gam.T * gam * jac
        shear = sum((integrand.subs(xi, p) * w for p, w in zip(pts, wts)), sp.zeros(6, 6)).applyfunc(sp.expand)
    K = (EI * bend + kGA * shear).applyfunc(tidy)
    return K, (L, EI, kGA)


def integrate_polynomial(expr, x, a=-1, b=1):
    """Exact integral of a polynomial in x from a to b, term by term (sympy).

    The element integrands of :func:`timoshenko_plane_stiffness` are polynomials in xi whose
    coefficients hold the symbols L_e, EI, kappa G A; integrating the expanded polynomial
    (``sympy.Poly.integrate``) gives the same result as ``sympy.integrate`` at a small part of its cost.

    Parameters
    ----------
    expr : sympy expression
        Polynomial in x (any other symbols are coefficients).
    x : sympy Symbol
        Integration variable (dimensionless here: the element coordinate xi).
    a, b : number or sympy expression
        Limits (default -1 and 1, the element's xi range).

    Notebook: 02_timoshenko_element.ipynb

    Examples
    --------
    >>> import sympy as sp
    >>> x, c = sp.symbols("x c")
    >>> integrate_polynomial(c * x ** 2 + x, x)
    2*c/3
    """
    import sympy as sp
    P = sp.Poly(sp.expand(expr), x).integrate()
    return sp.expand(P.eval(b) - P.eval(a))


def tidy(expr):
    """An entry of a symbolic element matrix in its shorter form: over one denominator unless that is longer.

    ``sympy.together`` puts the sum over a common denominator; it is kept when it has no more operations
    (``sympy.count_ops``) than the expanded sum. On the element matrices of :func:`timoshenko_plane_stiffness`
    and notebook 02 this is the form ``sympy.simplify`` returned, entry for entry (compared with sympy 1.14 when
    it replaced ``simplify`` there), at a small part of its cost. It only rewrites: the value is unchanged.

    Parameters
    ----------
    expr : sympy expression
        A rational function of the element's symbols.

    Notebook: 02_timoshenko_element.ipynb

    Examples
    --------
    >>> import sympy as sp
    >>> EI, L = sp.symbols("EI L_e", positive=True)
    >>> tidy(7 * EI / (3 * L) + 2 * L / 15)
    (35*EI + 2*L_e**2)/(15*L_e)
    >>> tidy(EI / (3 * L) - L / 30)
    EI/(3*L_e) - L_e/30
    """
    import sympy as sp
    e = sp.expand(expr)
    t = sp.together(e)
    return t if sp.count_ops(t) <= sp.count_ops(e) else e


# ====================================================================== Eq. (10)
def gep_from_newton():
    """Eq. (10) from Newton's second law on the three nodes of Fig. 3, in the frequency domain.

    Nodes: rotor node X (force F), shell X_bs (mass m_bs), tuning mass X_m (mass m); springs
    k_b (X - X_bs), k1 (X_bs - X_m), k2 (X_m - ground). Harmonic motion e^{i Omega t}::

        F        = k_b (X - X_bs)
        -W2 m_bs X_bs = k_b (X - X_bs) - k1 (X_bs - X_m)
        -W2 m    X_m  = k1 (X_bs - X_m) - k2 X_m              (W2 = Omega^2)

    Solve for X_bs, X_m and form F / X.

    Returns
    -------
    dict: symbols, 'k_eq' (derived F/X, one fraction in lowest terms), 'paper' (Eq. 10 as printed),
    'difference' (k_eq - paper in lowest terms: 0), 'X_bs', 'X_m' (back-substitution, per unit X).

    Notebook: 04_support_models.ipynb
    """
    import sympy as sp
    kb, k1, k2, mbs, m, W = sp.symbols("k_b k_1 k_2 m_bs m Omega")
    X, Xbs, Xm, F = sp.symbols("X X_bs X_m F")
    eqs = [sp.Eq(F, kb * (X - Xbs)),
           sp.Eq(-W ** 2 * mbs * Xbs, kb * (X - Xbs) - k1 * (Xbs - Xm)),
           sp.Eq(-W ** 2 * m * Xm, k1 * (Xbs - Xm) - k2 * Xm)]
    sol = sp.solve(eqs, [F, Xbs, Xm], dict=True)[0]

    def reduce(e):    # one fraction in lowest terms, common factors pulled out (simplify's form here, far cheaper)
        num, den = sp.fraction(sp.cancel(e))
        return sp.factor_terms(num) / sp.factor_terms(den)
    k_eq = reduce(sol[F] / X)
    paper = kb - kb ** 2 / (kb + k1 - W ** 2 * mbs - k1 ** 2 / (k1 + k2 - W ** 2 * m))
    return dict(kb=kb, k1=k1, k2=k2, mbs=mbs, m=m, Omega=W, equations=eqs, k_eq=k_eq, paper=paper,
                difference=reduce(k_eq - paper), X_bs=reduce(sol[Xbs] / X), X_m=reduce(sol[Xm] / X))


# ====================================================================== analytic beam
def timoshenko_pinned_exact(mode, length, E, G, rho, area, inertia, kappa):
    """Exact bending natural frequency [rad/s] of a pinned-pinned Timoshenko beam.

    With k = mode pi / L, omega solves the frequency equation::

        (rho A w^2 - kappa G A k^2)(rho I w^2 - E I k^2 - kappa G A) - (kappa G A k)^2 = 0,

    a quadratic in w^2; the lower root is the bending (flexural) branch.

    Parameters
    ----------
    mode : int
        Half-wave number n >= 1.
    length [m], E [Pa], G [Pa], rho [kg/m^3], area [m^2], inertia [m^4], kappa [-] : float

    Notebook: 02_timoshenko_element.ipynb
    """
    n = checks.integer("mode", mode, low=1)
    L = checks.positive("length", length, "m")
    k = n * np.pi / L
    kGA = kappa * G * area
    a = rho * area * rho * inertia
    b = -(rho * area * (E * inertia * k ** 2 + kGA) + kGA * k ** 2 * rho * inertia)
    c = kGA * k ** 2 * (E * inertia * k ** 2 + kGA) - (kGA * k) ** 2
    disc = np.sqrt(b * b - 4 * a * c)
    w2 = (-b - disc) / (2 * a)
    return float(np.sqrt(w2))


def fe_pinned_frequencies(rotor, n_modes=3):
    """Lowest bending frequencies [rad/s] of a rotor FE model pinned at both ends, at zero spin.

    u = w = 0 at the first and last node, rotations free; the generalised symmetric
    eigenproblem K phi = w^2 M phi on the remaining DOFs. The u and w planes give equal
    frequencies; one of each pair is returned.

    Notebook: 02_timoshenko_element.ipynb
    """
    last = rotor.n_nodes - 1
    fixed = [rotor.dof(0, "u"), rotor.dof(0, "w"), rotor.dof(last, "u"), rotor.dof(last, "w")]
    keep = np.setdiff1d(np.arange(rotor.n_dof), fixed)
    w2 = sla.eigh(rotor.K[np.ix_(keep, keep)], rotor.M[np.ix_(keep, keep)], eigvals_only=True,
                  subset_by_index=(0, 2 * n_modes - 1))
    return np.sqrt(w2[::2])


# ====================================================================== Eq. (13)-(17)
def state_space_modes(system, spin, trial_omega=None):
    """Eigenproblem of Eq. (13)-(17) with right and left eigenvectors.

    A = [[C_c, M_c], [M_c, 0]], B = [[K_c(Omega), 0], [0, -M_c]] with C_c = spin G1_c (+ bearing
    damping), and A y' + B y = 0. With y = Theta e^{s t}: s A Theta = -B Theta, i.e. the
    paper's Lambda A Theta = B Theta with Lambda = -s; the left problem uses A^T, B^T.
    Left eigenvectors are scaled so that Psi^T A Theta = I (Eq. 20); then Psi^T B Theta = Lambda
    (Eq. 21).

    Parameters
    ----------
    system : RotorSystem
    spin : float
        [rad/s], >= 0.
    trial_omega : float, optional
        [rad/s], needed for frequency-dependent supports.

    Returns
    -------
    dict with A, B (2N x 2N), s (eigenvalues, 1/s), Theta, Psi.

    Notebook: 05_campbell.ipynb
    """
    from .modal import system_matrices
    spin = float(checks.speeds("spin", spin)[0])
    M, C, K = system_matrices(system, spin, trial_omega)
    n = M.shape[0]
    Z = np.zeros((n, n))
    A = np.block([[C, M], [M, Z]]).astype(complex)
    B = np.block([[K, Z], [Z, -M]]).astype(complex)
    lam, vl, vr = sla.eig(-B, A, left=True, right=True)
    Psi = vl.conj()                      # scipy: vl^H (-B) = lam vl^H A  ->  Psi^T = vl^H
    scale = np.einsum("ij,ik,kj->j", Psi, A, vr)
    Psi = Psi / scale
    return dict(A=A, B=B, s=lam, Theta=vr, Psi=Psi)
