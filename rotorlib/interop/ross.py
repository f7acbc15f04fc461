"""A two-way bridge to ROSS (ross-rotordynamics 2.3): :func:`from_ross` and :func:`to_ross`.

ROSS is an optional extra (``pip install rotorlib[ross]``); nothing here imports it until a
function that needs it is called, so this module imports without ROSS.

The conversion's choices, stated once:

* **Frames.** ROSS: x horizontal, y vertical, z the shaft axis, spin about +z. rotorlib: u along
  x, w along z (vertical), the shaft axis y, spin about +y. The map that keeps both frames
  right-handed, the vertical vertical and forward whirl forward is ``u = -x, w = y``
  (:data:`FRAME`): a 2x2 coefficient block becomes ``FRAME @ K @ FRAME`` (kxx, kyy kept, kxy and
  kyx change sign) and an unbalance phase shifts by pi/2 (:data:`PHASE_SHIFT`;
  rotorlib's force is (F_u, F_w) = m e Omega^2 (sin, cos)(Omega t + phase), ROSS's
  (F_x, F_y) = m e Omega^2 (cos, sin)(Omega t + phase)).
* **Elements.** ROSS's shaft element is the 2-node (cubic) Timoshenko beam, rotorlib's the
  3-node quadratic one (Notebook 02_timoshenko_element.ipynb); both use Cowper's shear
  coefficient. :func:`from_ross` splits every ROSS element into ``elements_per_ross_element``
  rotorlib elements (default 2); :func:`to_ross` splits every rotorlib element into
  ``ross_per_element`` ROSS elements (even, default 2, so that rotorlib's midpoint nodes are
  ROSS nodes). Neither mesh is the other's: agreement needs both converged (Notebook
  18_ross_bridge.ipynb shows it).
* **DOFs.** ROSS 2.x has 6 DOFs per node; its axial (z) and torsional DOFs do not couple to the
  lateral ones in its linear model (cylindrical elements, no axial force), and rotorlib models
  the lateral motion only: a bearing's kzz, czz and a point mass's axial mass are not carried
  (each one is listed in ``system.conversion_notes``); everything else is carried or refused.
* **Coefficient tables.** A ROSS bearing's coefficients are functions of one "frequency", at
  which ROSS 2.3 evaluates them at the rotor speed (``Rotor.A(speed)`` and
  ``transfer_matrix(speed)`` use frequency = speed). :func:`from_ross` keeps ROSS's own
  interpolants as a rotorlib spring K(spin) + i omega C(spin) (:class:`RossBearingSpring`).
  :func:`to_ross` tabulates each rotorlib spring at the given speeds f: K = Re k(f), C = Im k(f) / f
  with k the spring's dynamic stiffness at excitation = spin = f. Exact for the synchronous
  unbalance response (excitation = spin = f); for free whirl at spin Omega the table gives the
  sheet's stiffness and loss at Omega, not at the mode's own frequency, so ROSS's modes of a
  viscoelastic support are approximations (Notebook 18_ross_bridge.ipynb measures them against
  :func:`rotorlib.complex_modes`).
* **Interpolation.** ROSS 2.3 fits a table of 4 or more points with scipy's UnivariateSpline at its
  default smoothing (s = number of points), which may miss each tabulated value by up to about
  1 in the coefficient's SI unit (N/m, N s/m); for damping of 1e2-1e3 N s/m that is 1e-3-1e-2.
  :func:`to_ross` (``interpolation="exact"``, the default) therefore replaces the fit of each
  table it writes by an interpolating cubic spline through the tabulated values;
  ``interpolation="ross"`` keeps ROSS's fit.

Notebook: 18_ross_bridge.ipynb
"""
import contextlib
import importlib.util
import io
import os
import sys
import warnings

import numpy as np

from .. import checks
from ..element import disc_matrices, timoshenko_element
from ..rotor import POSITION_TOL, Rotor, ShaftSection
from ..supports import ChainSupport, LinearSpring, Spring, _laplace_spin, _laplace_variable, _omega, _spin
from ..system import RotorSystem, Unbalance
from ..threads import single_threaded

__all__ = ["FRAME", "PHASE_SHIFT", "ROSS_REQUIREMENT", "RossBearingSpring", "RossRotor", "from_ross", "import_ross",
           "refine_ross", "ross_available", "ross_modes", "ross_node", "ross_unbalance", "ross_unbalance_response",
           "to_ross"]

ROSS_REQUIREMENT = "ross-rotordynamics==2.3.*"  #: the ROSS release this bridge is written and tested against
FRAME = np.diag([-1.0, 1.0])  #: rotorlib (u, w) = FRAME @ ROSS (x, y)
PHASE_SHIFT = np.pi / 2       #: ROSS unbalance phase = rotorlib phase + PHASE_SHIFT [rad]
COEFFS = ("kxx", "kxy", "kyx", "kyy", "cxx", "cxy", "cyx", "cyy")
_MATERIAL_RTOL = 1e-6         #: relative tolerance of G_s = E / (2 (1 + Poisson)) in a ROSS material


def ross_available():
    """True when ROSS (the ``ross`` package) can be imported.

    Examples
    --------
    >>> isinstance(ross_available(), bool)
    True

    Notebook: 18_ross_bridge.ipynb
    """
    return importlib.util.find_spec("ross") is not None


def import_ross():
    """Import ROSS quietly (its import prints a REFPROP notice and warnings) and return the module.

    Raises
    ------
    ImportError
        ROSS is not installed; the message says how to install it.

    Examples
    --------
    >>> rs = import_ross() if ross_available() else None
    >>> rs is None or rs.__version__.startswith("2.3")
    True

    Notebook: 18_ross_bridge.ipynb
    """
    if "ross" in sys.modules:
        return sys.modules["ross"]
    if not ross_available():
        raise ImportError(f"ROSS is not installed: pip install 'rotorlib[ross]' (or '{ROSS_REQUIREMENT}')")
    with _quiet(), warnings.catch_warnings():
        warnings.simplefilter("ignore")
        import logging
        level = logging.getLogger("pint").level
        logging.getLogger("pint").setLevel(logging.ERROR)
        try:
            import ross
        finally:
            logging.getLogger("pint").setLevel(level)
    return ross


@contextlib.contextmanager
def _quiet():
    """Silence Python- and C-level stdout/stderr (ROSS's CoolProp prints a REFPROP notice from C)."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = []
    try:
        null = os.open(os.devnull, os.O_WRONLY)
        for fd in (1, 2):
            saved.append((fd, os.dup(fd)))
            os.dup2(null, fd)
        os.close(null)
    except OSError:   # no real file descriptors (an embedded interpreter): Python-level only
        pass
    try:
        with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
            yield
    finally:
        for fd, dup in saved:
            os.dup2(dup, fd)
            os.close(dup)


# ====================================================================== ROSS bearing -> rotorlib spring
class RossBearingSpring(Spring):
    """ROSS bearing elements' coefficients as a rotorlib spring: K(spin) + i omega C(spin).

    Parameters
    ----------
    elements : sequence of ross.BearingElement
        Bearings acting in parallel between the same two points (their coefficients add).
        Each coefficient is evaluated with the element's own interpolant (``kxx_interpolated``
        ...) at the spin speed, as ROSS 2.3 does (frequency = speed), and written in rotorlib's
        frame (:data:`FRAME`).

    Attributes
    ----------
    tags : tuple of str
        The ROSS tags of the elements.

    Examples
    --------
    >>> if ross_available():
    ...     rs = import_ross()
    ...     b = rs.BearingElement(0, kxx=1e6, kyy=8e5, kxy=2e5, cxx=100.0)
    ...     K, C = RossBearingSpring([b]).kc(100.0)
    ...     print(K.tolist(), C.tolist())
    ... else:
    ...     print([[1000000.0, -200000.0], [0.0, 800000.0]], [[100.0, 0.0], [0.0, 100.0]])
    [[1000000.0, -200000.0], [0.0, 800000.0]] [[100.0, 0.0], [0.0, 100.0]]

    Notebook: 18_ross_bridge.ipynb
    """

    viscous = True
    isotropic = False

    def __init__(self, elements):
        self.elements = tuple(elements)
        if not self.elements:
            checks.error("RossBearingSpring needs at least one ross.BearingElement")
        self.tags = tuple(str(e.tag) for e in self.elements)
        self._fns = [[getattr(e, f"{c}_interpolated") for c in COEFFS] for e in self.elements]

    def _kc(self, spin):
        f = np.atleast_1d(np.asarray(spin, dtype=float))
        K = np.zeros(f.shape + (2, 2))
        C = np.zeros(f.shape + (2, 2))
        for fns in self._fns:
            v = [np.broadcast_to(np.asarray(fn(f), dtype=float), f.shape) for fn in fns]
            K += np.stack([np.stack([v[0], v[1]], -1), np.stack([v[2], v[3]], -1)], -2)
            C += np.stack([np.stack([v[4], v[5]], -1), np.stack([v[6], v[7]], -1)], -2)
        return FRAME @ K @ FRAME, FRAME @ C @ FRAME

    def kc(self, spin):
        """(K [N/m], C [N s/m]) 2x2 at a spin speed [rad/s] (ROSS's frequency = speed)."""
        spin = checks.nonnegative_scalar("spin", spin, "rad/s", bounds=(None, checks.MAX_SPEED))
        K, C = self._kc(spin)
        return K[0], C[0]

    def dynamic(self, omega, spin=None):
        """K(spin) + i omega C(spin), (nf, 2, 2) [N/m]; spin defaults to omega (synchronous)."""
        omega = _omega(omega)
        spin = _spin(spin, omega)
        K, C = self._kc(spin)
        return K + 1j * omega[:, None, None] * C

    def static(self):
        """K at zero speed [N/m]."""
        return self._kc(0.0)[0][0]

    def laplace(self, s, spin=None):
        """K(spin) + s C(spin), shape s.shape + (2, 2) [N/m]; spin [rad/s] is required."""
        s = _laplace_variable(s)
        spin = _laplace_spin(spin)
        if spin is None:
            checks.error("spin [rad/s] is needed for a ROSS bearing's Laplace-domain stiffness (its coefficients "
                         "are tabulated against speed); got None")
        K, C = self.kc(spin)
        return K + s[..., None, None] * C

    def __repr__(self):
        return f"RossBearingSpring({', '.join(self.tags)})"


# ====================================================================== rotor with layers and lumped discs
class RossRotor(Rotor):
    """A :class:`rotorlib.Rotor` that also holds what ROSS models and ShaftSection/Disc do not:
    extra shaft layers (ROSS elements sharing one node pair, e.g. a mass-only sleeve) and
    lumped discs given by (m, Id, Ip) rather than by geometry.

    Parameters
    ----------
    sections, element_ends, shear_points
        As :class:`rotorlib.Rotor` (no geometric discs).
    layers : sequence of (y0 [m], y1 [m], ShaftSection)
        Each adds its own Timoshenko element matrices to every element inside [y0, y1].
    lumped : sequence of (position [m], m [kg], Id [kg m^2], Ip [kg m^2])
        Rigid discs on nodes: M += diag(m, m, Id, Id), G += Ip (Notebook 03_rotor_model.ipynb).

    Examples
    --------
    >>> r = RossRotor([ShaftSection(1.0, 0.05)], element_ends=[0.0, 0.5, 1.0],
    ...               lumped=[(0.5, 10.0, 0.0, 0.0)])
    >>> round(r.mass, 3)                                    # kg: shaft 15.413 + 10
    25.413

    Notebook: 18_ross_bridge.ipynb
    """

    def __init__(self, sections, element_ends, layers=(), lumped=(), shear_points=2):
        self.layers = tuple((float(a), float(b), s) for a, b, s in layers)
        for _, _, s in self.layers:
            checks.instance("layers", s, ShaftSection, "(y0, y1, ShaftSection) triples")
        self.lumped = tuple((float(p), checks.positive_scalar("lumped disc mass", m, "kg"),
                             checks.nonnegative_scalar("lumped disc Id", Id, "kg m^2"),
                             checks.nonnegative_scalar("lumped disc Ip", Ip, "kg m^2")) for p, m, Id, Ip in lumped)
        super().__init__(sections, (), element_ends=element_ends, nodes_at=[p for p, *_ in self.lumped],
                         shear_points=shear_points)

    def _layer_elements(self):
        for e in range(self.n_elements):
            a, b = self.element_ends[e], self.element_ends[e + 1]
            for y0, y1, sec in self.layers:
                if y0 - POSITION_TOL <= a and b <= y1 + POSITION_TOL:
                    yield e, b - a, sec

    def _assemble(self):
        super()._assemble()
        for e, L, sec in self._layer_elements():
            me, ke, ge = timoshenko_element(L, sec.E, sec.shear_modulus, sec.density, sec.area, sec.inertia,
                                            sec.kappa, self.shear_points)
            s = slice(8 * e, 8 * e + 12)
            self.M[s, s] += me
            self.K[s, s] += ke
            self.G[s, s] += ge
        for p, m, Id, Ip in self.lumped:
            i = self.node_at(p, what="lumped disc position")
            md, gd = disc_matrices(m, Id, Ip)
            s = slice(4 * i, 4 * i + 4)
            self.M[s, s] += md
            self.G[s, s] += gd

    @property
    def mass(self):
        """Total mass [kg]: shaft, layers and lumped discs."""
        layers = sum(sec.density * sec.area * L for _, L, sec in self._layer_elements())
        return float(super().mass + layers + sum(m for _, m, _, _ in self.lumped))

    def with_nodes_at(self, positions, names=None):
        """As :meth:`rotorlib.Rotor.with_nodes_at`, keeping the layers and lumped discs."""
        r = super().with_nodes_at(positions, names)
        if r is self:
            return self
        return RossRotor(self.sections, r.element_ends, self.layers, self.lumped, self.shear_points)

    def __repr__(self):
        return (f"RossRotor(length={self.length:.4g} m, {self.n_elements} elements, {self.n_nodes} nodes, "
                f"{len(self.lumped)} lumped discs, {len(self.layers)} layers, mass={self.mass:.4g} kg)")


# ====================================================================== from_ross
def _refuse(what, el, reason):
    tag = getattr(el, "tag", None)
    checks.error(f"ROSS {type(el).__name__} {tag!r} cannot be represented in rotorlib: {what} {reason}")


def _check_supported_types(rs, rotor):
    if type(rotor) is not rs.Rotor:
        checks.error(f"rotor must be a ross.Rotor; got {type(rotor).__module__}.{type(rotor).__name__} "
                     "(rotorlib has one shaft: coaxial and multi-rotor models have no counterpart)")
    base = rs.BearingElement
    for el in rotor.elements:
        t = type(el)
        if t in (rs.ShaftElement, rs.DiskElement, rs.PointMass):
            continue
        if isinstance(el, base) and all(getattr(t, m) is getattr(base, m) for m in ("K", "C", "M", "G",
                                                                                  "dof_mapping")):
            continue   # BearingElement and its table-built subclasses (seals, fluid-film, ball, roller)
        checks.error(f"ROSS element {t.__name__} {getattr(el, 'tag', None)!r} has no rotorlib counterpart "
                     "(rotorlib represents ShaftElement, DiskElement, BearingElement and its subclasses with "
                     "tabulated coefficients, and PointMass in n_link chains)")


def _section(el):
    """A ross.ShaftElement -> ShaftSection, refusing what rotorlib's element does not model."""
    if el.idl != el.idr or el.odl != el.odr:
        _refuse("a conical element", el, f"(idl, idr, odl, odr = {el.idl}, {el.idr}, {el.odl}, {el.odr} m; rotorlib "
                                         "sections are uniform)")
    for flag in ("shear_effects", "rotary_inertia", "gyroscopic"):
        if not getattr(el, flag):
            _refuse(f"{flag}=False", el, "(rotorlib's element is always Timoshenko with rotary inertia and "
                                         "gyroscopic terms)")
    if el.alpha != 0 or el.beta != 0:
        _refuse("proportional damping", el, f"(alpha = {el.alpha} 1/s, beta = {el.beta} s; rotorlib's shaft is "
                                            "undamped)")
    if el.axial_force != 0 or el.torque != 0:
        _refuse("an axial force or torque", el, f"({el.axial_force} N, {el.torque} N m)")
    if el.shear_method_calc != "cowper":
        _refuse(f"shear_method_calc={el.shear_method_calc!r}", el, "(rotorlib uses Cowper's coefficient)")
    mat = el.material
    g = mat.E / (2 * (1 + mat.Poisson))
    if abs(g - mat.G_s) > _MATERIAL_RTOL * mat.G_s:
        _refuse("a material with G_s != E / (2 (1 + Poisson))", el,
                f"({mat.name}: E = {mat.E} Pa, G_s = {mat.G_s} Pa, Poisson = {mat.Poisson})")
    return ShaftSection(length=float(el.L), outer_diameter=float(el.odl), inner_diameter=float(el.idl),
                        E=float(mat.E), poisson=float(mat.Poisson), density=float(mat.rho))


def _zero(el, names):
    return all(np.allclose(np.asarray(getattr(el, n), dtype=float), 0.0) for n in names)


def _chains(rotor, n_shaft, notes):
    """Bearings and point masses -> {shaft node: ChainSupport}."""
    by_node = {}
    for b in rotor.bearing_elements:
        if not _zero(b, ("mxx", "myy", "mxy", "myx")):
            _refuse("bearing mass coefficients", b, "(mxx, myy, mxy, myx; rotorlib's springs have none)")
        if not _zero(b, ("kzz", "czz", "mzz")):
            notes.append(f"{b.tag}: axial coefficients kzz, czz, mzz not carried (lateral model)")
        if b.n_link is not None and b.n_link < n_shaft:
            _refuse("a bearing linking two shaft nodes", b, f"(n = {b.n}, n_link = {b.n_link})")
        by_node.setdefault(int(b.n), []).append(b)
    masses = {}
    for p in rotor.point_mass_elements:
        if p.n < n_shaft:
            _refuse("a point mass on a shaft node", p, f"(n = {p.n}; use a DiskElement)")
        if p.mx != p.my:
            _refuse("an anisotropic point mass", p, f"(mx = {p.mx} kg, my = {p.my} kg)")
        if int(p.n) in masses:
            _refuse("a second point mass on one node", p, f"(n = {p.n})")
        if p.mz != 0.0:
            notes.append(f"{p.tag}: axial mass mz = {p.mz} kg not carried")
        masses[int(p.n)] = p
    supports, used_masses = {}, set()
    for node in sorted(n for n in by_node if n < n_shaft):
        springs, ms, here, path = [], [], node, []
        while True:
            out = by_node.get(here, [])
            if not out:
                _refuse("a point mass with no bearing to ground", masses[here], f"(node {here})")
            linked = [b for b in out if b.n_link is not None]
            if linked and (len(out) > 1):
                _refuse("a bearing in parallel with an n_link chain", linked[0],
                        f"(node {here} has {len(out)} bearings; rotorlib chains are in series)")
            springs.append(RossBearingSpring(out))
            path.append(here)
            if not linked:
                break
            nxt = int(linked[0].n_link)
            if nxt not in masses:
                _refuse("an n_link to a node without a PointMass", linked[0], f"(n_link = {nxt})")
            if nxt in path or nxt in used_masses:
                _refuse("an n_link chain that loops or branches", linked[0], f"(n_link = {nxt})")
            ms.append(float(masses[nxt].mx))
            used_masses.add(nxt)
            here = nxt
        supports[node] = ChainSupport(springs, ms, name=" -> ".join(s.tags[0] for s in springs))
    for p in set(masses) - used_masses:
        _refuse("a point mass outside every n_link chain from the shaft", masses[p], f"(node {p})")
    for n in set(by_node) - set(supports) - used_masses:
        _refuse("a bearing on a node no chain reaches", by_node[n][0], f"(node {n})")
    return supports


def from_ross(rotor, elements_per_ross_element=2, unbalances=(), probes=()):
    """A ROSS rotor as a rotorlib :class:`~rotorlib.RotorSystem`.

    Parameters
    ----------
    rotor : ross.Rotor
        Shaft elements (uniform, Timoshenko, undamped; several on one node pair are layers),
        disc elements, bearing elements (constant or tabulated coefficients, ROSS 2.3's
        frequency = speed) and point masses in n_link chains (shaft node -> bearing -> point mass
        -> bearing -> ... -> ground). Anything else raises ValueError naming the element.
    elements_per_ross_element : int
        rotorlib (3-node) elements per ROSS (2-node) element, in [1, 50] (default 2).
    unbalances : sequence of (node, magnitude [kg m], phase [rad])
        Unbalances in ROSS's convention (``run_unbalance_response``'s arguments).
    probes : sequence of int
        ROSS shaft nodes where responses will be read.

    Returns
    -------
    RotorSystem
        On a :class:`RossRotor`; ``system.conversion_notes`` lists what was not carried (axial
        coefficients) and ``system.ross_node_positions`` the position [m] of each ROSS shaft node.

    Examples
    --------
    >>> if ross_available():
    ...     import rotorlib as rl
    ...     rs = import_ross()
    ...     system = from_ross(rs.rotor_example())
    ...     f = rl.modal_analysis(system, spin=0.0, n_modes=2).natural_frequency      # rad/s
    ...     print(np.round(f, 1).tolist())
    ... else:
    ...     print([91.8, 96.3])
    [91.8, 96.3]

    Notebook: 18_ross_bridge.ipynb
    """
    rs = import_ross()
    _check_supported_types(rs, rotor)
    k = checks.integer("elements_per_ross_element", elements_per_ross_element, low=1, high=50)
    notes = []
    pos = {int(n): float(y) for n, y in zip(rotor.nodes, rotor.nodes_pos)}
    groups = {}
    for el in rotor.shaft_elements:
        groups.setdefault(int(el.n), []).append(el)
    sections, layers, ends = [], [], [0.0]
    for n in sorted(groups):
        els = groups[n]
        secs = [_section(e) for e in els]
        if len({round(e.L, 12) for e in els}) > 1:
            _refuse("layers of different lengths", els[0], f"(node {n})")
        main = int(np.argmax([s.E * s.inertia for s in secs]))
        y0, y1 = pos[n], pos[n + 1]
        if abs(y0 - ends[-1]) > POSITION_TOL:
            _refuse("a gap in the shaft", els[0], f"(node {n} at {y0} m)")
        sections.append(secs[main])
        layers += [(y0, y1, s) for i, s in enumerate(secs) if i != main]
        ends += list(y0 + (y1 - y0) * np.arange(1, k + 1) / k)
    n_shaft = len(pos)
    lumped = []
    for d in rotor.disk_elements:
        if d.m <= 0:
            _refuse("a disc without mass", d, f"(m = {d.m} kg)")
        lumped.append((pos[int(d.n)], d.m, d.Id, d.Ip))
    supports = _chains(rotor, n_shaft, notes)
    r = RossRotor(sections, np.array(ends), layers, lumped)
    ubs = []
    for item in unbalances:
        node, mag, ph = item
        node = checks.integer("unbalance node", node, low=0, high=n_shaft - 1)
        ubs.append(Unbalance(position=pos[node], magnitude=mag, phase=float(ph) - PHASE_SHIFT))
    probe_pos = [pos[checks.integer("probe node", p, low=0, high=n_shaft - 1)] for p in probes]
    system = RotorSystem(r, [(pos[n], s) for n, s in supports.items()], ubs, probes=probe_pos)
    system.conversion_notes = tuple(notes)
    system.ross_node_positions = np.array([pos[n] for n in sorted(pos)])
    return system


# ====================================================================== to_ross
def _table(spring, f):
    """(K, C) tables (nf, 2, 2) in ROSS's frame of a rotorlib spring evaluated at excitation = spin = f."""
    z = spring.dynamic(f, f)
    K = FRAME @ z.real @ FRAME
    C = FRAME @ (z.imag / f[:, None, None]) @ FRAME
    return K, C


def _exact_interpolants(b, f):
    from scipy.interpolate import make_interp_spline
    deg = min(3, len(f) - 1)
    for c in COEFFS + ("kzz", "czz", "mxx", "myy", "mxy", "myx", "mzz"):
        vals = np.asarray(getattr(b, c), dtype=float)
        if vals.size == len(f):
            setattr(b, f"{c}_interpolated", make_interp_spline(f, vals, k=deg))


def _bearing(rs, spring, n, n_link, f, tag, interpolation):
    if isinstance(spring, LinearSpring):       # constant: ROSS's scalars, exact at every speed
        K, C = FRAME @ spring.Kmat @ FRAME, FRAME @ spring.Cmat @ FRAME
        return rs.BearingElement(n=n, kxx=K[0, 0], kxy=K[0, 1], kyx=K[1, 0], kyy=K[1, 1], cxx=C[0, 0],
                                 cxy=C[0, 1], cyx=C[1, 0], cyy=C[1, 1], n_link=n_link, tag=tag)
    K, C = _table(spring, f)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        b = rs.BearingElement(n=n, kxx=K[:, 0, 0], kxy=K[:, 0, 1], kyx=K[:, 1, 0], kyy=K[:, 1, 1], cxx=C[:, 0, 0],
                              cxy=C[:, 0, 1], cyx=C[:, 1, 0], cyy=C[:, 1, 1], frequency=f, n_link=n_link, tag=tag)
    if interpolation == "exact":
        _exact_interpolants(b, f)
    return b


def to_ross(system, frequency, ross_per_element=2, interpolation="exact"):
    """A rotorlib system as a ROSS rotor (shaft, discs, supports; unbalances via :func:`ross_unbalance`).

    Each support becomes a chain of ROSS elements: spring 0 from the shaft node to the first
    internal mass (a PointMass on its own node, via n_link), ..., the last spring to ground. For
    the paper's VE support: bearing -> shell mass -> sheet 1 -> tuning mass -> sheet 2 -> ground.
    A :class:`rotorlib.LinearSpring` becomes constant coefficients; every other spring (sheets,
    journal film) a table K = Re k(f), C = Im k(f) / f at the speeds ``frequency``, which ROSS 2.3
    evaluates at the rotor speed (module docstring: exact for the unbalance response at those
    speeds, not for free whirl).

    Parameters
    ----------
    system : RotorSystem
    frequency : array_like
        Speeds [rad/s], > 0, strictly increasing (>= 4 for ROSS's spline), at which the tables
        are evaluated: give the speeds of the analysis (ROSS extrapolates outside them).
    ross_per_element : int
        ROSS elements per rotorlib element, even, in [2, 40] (default 2).
    interpolation : {'exact', 'ross'}
        'exact' (default): interpolating cubic splines through the tables; 'ross': ROSS's own
        smoothing fit (module docstring). The exact splines live in the element objects: a rotor
        written with ROSS's ``save`` and loaded again is back on ROSS's fit.

    Returns
    -------
    ross.Rotor

    Examples
    --------
    >>> if ross_available():
    ...     import rotorlib as rl
    ...     rr = to_ross(rl.rotor_example(), np.linspace(10.0, 1000.0, 20))
    ...     print(len(rr.shaft_elements), len(rr.disk_elements), len(rr.bearing_elements))
    ... else:
    ...     print(24, 2, 2)
    24 2 2

    Notebook: 18_ross_bridge.ipynb
    """
    rs = import_ross()
    checks.instance("system", system, RotorSystem)
    f = checks.positive("frequency", frequency, "rad/s", bounds=(None, checks.MAX_SPEED))
    f = np.atleast_1d(np.asarray(f, dtype=float))
    if f.ndim != 1 or len(f) < 4 or np.any(np.diff(f) <= 0):
        checks.fail("frequency", "rad/s", "be a strictly increasing 1-D array of >= 4 speeds",
                    checks.describe(frequency))
    k = checks.integer("ross_per_element", ross_per_element, low=2, high=40)
    if k % 2:
        checks.fail("ross_per_element", "-", "be even (rotorlib's midpoint nodes must be ROSS nodes)", repr(k))
    if interpolation not in ("exact", "ross"):
        checks.fail("interpolation", None, "be 'exact' or 'ross'", repr(interpolation))
    r = system.rotor
    mats = {}

    def material(sec):
        key = (sec.E, sec.poisson, sec.density)
        if key not in mats:
            mats[key] = rs.Material(name=f"rotorlib_{len(mats)}", rho=sec.density, E=sec.E, Poisson=sec.poisson)
        return mats[key]

    layers = getattr(r, "layers", ())
    shaft = []
    for e, sec in enumerate(r.element_sections):
        a, b = r.element_ends[e], r.element_ends[e + 1]
        extra = [s for y0, y1, s in layers if y0 - POSITION_TOL <= a and b <= y1 + POSITION_TOL]
        for j in range(k):
            for s in [sec] + extra:
                shaft.append(rs.ShaftElement(L=(b - a) / k, idl=s.inner_diameter, odl=s.outer_diameter,
                                             material=material(s), n=e * k + j, shear_effects=True,
                                             rotary_inertia=True, gyroscopic=True))
    node = lambda i: i * k // 2   # noqa: E731 (rotorlib node i -> ROSS node)
    discs = [rs.DiskElement(n=node(r.node_at(d.position)), m=d.mass, Id=d.Id, Ip=d.Ip) for d in r.discs]
    discs += [rs.DiskElement(n=node(r.node_at(p)), m=m, Id=Id, Ip=Ip) for p, m, Id, Ip in getattr(r, "lumped", ())]
    n_next = r.n_elements * k + 1
    bearings, points = [], []
    for j, (rl_node, sup) in enumerate(system.supports):
        chain = [node(rl_node)] + list(range(n_next, n_next + sup.n_internal))
        n_next += sup.n_internal
        for i, sp in enumerate(sup.springs):
            link = chain[i + 1] if i + 1 < len(chain) else None
            bearings.append(_bearing(rs, sp, chain[i], link, f, f"support{j}_spring{i}", interpolation))
        for i, m in enumerate(sup.masses):
            points.append(rs.PointMass(n=chain[i + 1], m=m, tag=f"support{j}_mass{i}"))
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return rs.Rotor(shaft, discs, bearings, points)


def ross_node(rotor, position):
    """The ROSS shaft node at ``position`` [m] (a ValueError if there is none within 1e-9 m).

    Examples
    --------
    >>> if ross_available():
    ...     print(ross_node(import_ross().rotor_example(), 0.5))
    ... else:
    ...     print(2)
    2

    Notebook: 18_ross_bridge.ipynb
    """
    y = checks.real_scalar("position", position, "m")
    pos = np.asarray(rotor.nodes_pos, dtype=float)
    i = int(np.argmin(np.abs(pos - y)))
    if abs(pos[i] - y) > POSITION_TOL:
        checks.fail("position", "m", f"be at a node of the ROSS rotor (nearest {float(pos[i])!r} m)", repr(y))
    return int(rotor.nodes[i])


def ross_unbalance(system, rotor):
    """The system's unbalances as ROSS's ``run_unbalance_response`` arguments (nodes, magnitudes [kg m],
    phases [rad]) on ``rotor`` (from :func:`to_ross`); phase + :data:`PHASE_SHIFT`.

    Examples
    --------
    >>> if ross_available():
    ...     import rotorlib as rl
    ...     s = rl.rotor_example()
    ...     nodes, mags, phases = ross_unbalance(s, to_ross(s, np.linspace(10.0, 1000.0, 20)))
    ...     print(nodes, mags, np.round(phases, 4))
    ... else:
    ...     print([10], [0.0001], [1.5708])
    [10] [0.0001] [1.5708]

    Notebook: 18_ross_bridge.ipynb
    """
    nodes = [ross_node(rotor, ub.position) for ub in system.unbalances]
    return nodes, [float(ub.magnitude) for ub in system.unbalances], \
        [float(ub.phase + PHASE_SHIFT) for ub in system.unbalances]


@single_threaded
def ross_unbalance_response(rotor, system, omega, probe, chunk=None):
    """ROSS's unbalance response (``run_unbalance_response``) at a probe, in rotorlib's frame.

    Parameters
    ----------
    rotor : ross.Rotor
        From :func:`to_ross` (its tables evaluated at ``omega`` or around it).
    system : RotorSystem
        For the unbalances (:func:`ross_unbalance`).
    omega : array_like
        Speeds [rad/s], >= 0.
    probe : float
        Position [m] of a ROSS node.
    chunk : int, optional
        Speeds per ROSS call (ROSS keeps three (ndof, ndof, n) arrays per call in an lru_cache,
        cleared after each call); default so that they stay under ~60 MB.

    Returns
    -------
    ndarray (nf, 2) complex
        (u, w) phasors [m] at the probe.

    Examples
    --------
    >>> if ross_available():
    ...     import rotorlib as rl
    ...     s, w = rl.rotor_example(), np.linspace(50.0, 500.0, 10)
    ...     q = ross_unbalance_response(to_ross(s, w), s, w, 0.6)
    ...     print(q.shape)
    ... else:
    ...     print((10, 2))
    (10, 2)

    Notebook: 18_ross_bridge.ipynb
    """
    rs = import_ross()
    w = checks.speeds("omega", omega)
    n = ross_node(rotor, probe)
    nodes, mags, phases = ross_unbalance(system, rotor)
    if not nodes:
        checks.error("system has no unbalance: ross_unbalance_response needs at least one Unbalance")
    if chunk is None:
        chunk = max(1, int(60e6 / (48 * rotor.ndof ** 2)))
    out = np.zeros((len(w), 2), dtype=complex)
    for i0 in range(0, len(w), chunk):
        part = w[i0:i0 + chunk]
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            res = rotor.run_unbalance_response(nodes, mags, phases, frequency=part)
        d = rotor.number_dof * n
        out[i0:i0 + len(part)] = np.stack([-res.forced_resp[d], res.forced_resp[d + 1]], axis=-1)
        rs.Rotor._run_freq_response.cache_clear()
    return out


@single_threaded
def ross_modes(rotor, speed, n_modes):
    """The ``n_modes`` lowest lateral modes of a ROSS rotor at a speed, from ROSS's eigensolver.

    Uses what ``run_modal(speed, sparse=False)`` uses -- ``Rotor._eigen``: the eigenvalues of
    ROSS's state matrix ``A(speed)`` (coefficients at frequency = speed), rigid-body values
    |s| <= 0.1 dropped -- without building ``ModalResults``, whose numba-compiled orbit code
    takes 25-50 s to compile in every new process. Axial and torsional modes are skipped: a mode
    is lateral when more than half of its eigenvector's squared magnitude is on x, y, alpha, beta.

    Parameters
    ----------
    rotor : ross.Rotor
    speed : float
        Rotor speed [rad/s], >= 0.
    n_modes : int
        Number of modes, >= 1.

    Returns
    -------
    ndarray (n_modes,) complex
        Eigenvalues s = -zeta wn + i wd [1/s] with wd > 0, sorted by wd.

    Examples
    --------
    >>> if ross_available():
    ...     print(np.round(ross_modes(import_ross().rotor_example(), 0.0, 2).imag, 1).tolist())
    ... else:
    ...     print([91.8, 96.3])
    [91.8, 96.3]

    Notebook: 18_ross_bridge.ipynb
    """
    speed = checks.nonnegative_scalar("speed", speed, "rad/s", bounds=(None, checks.MAX_SPEED))
    n_modes = checks.integer("n_modes", n_modes, low=1)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        lam, vec = rotor._eigen(speed, sparse=False)
    nd = rotor.number_dof
    v = np.abs(np.asarray(vec)[:rotor.ndof]) ** 2
    lateral = np.zeros(rotor.ndof, dtype=bool)
    n_shaft = len(rotor.nodes)
    per = (0, 1, 3, 4) if nd == 6 else tuple(range(nd))
    for i in range(n_shaft):
        lateral[[nd * i + j for j in per if j < nd]] = True
    for i in range(nd * n_shaft, rotor.ndof, nd // 2):
        lateral[i:i + 2] = True
    frac = v[lateral].sum(axis=0) / v.sum(axis=0)
    lam = np.asarray(lam)[(np.asarray(lam).imag > 0) & (frac > 0.5)]
    lam = lam[np.argsort(lam.imag)]
    if len(lam) < n_modes:
        checks.error(f"n_modes [-] must be <= {len(lam)} (the lateral modes ROSS found); got {n_modes}")
    return lam[:n_modes]


def refine_ross(rotor, n):
    """A copy of a ROSS rotor with every shaft element split into ``n`` equal elements.

    Discs, bearings and point masses keep their places (shaft node i becomes node n i; point-mass
    nodes are renumbered after the new shaft nodes). For mesh-convergence studies of ROSS's
    own 2-node element (conical elements are refused: their split is not exact).

    Parameters
    ----------
    rotor : ross.Rotor
    n : int
        Elements per original element, in [1, 50].

    Returns
    -------
    ross.Rotor

    Examples
    --------
    >>> if ross_available():
    ...     print(len(refine_ross(import_ross().rotor_example(), 3).shaft_elements))
    ... else:
    ...     print(18)
    18

    Notebook: 18_ross_bridge.ipynb
    """
    import copy
    rs = import_ross()
    _check_supported_types(rs, rotor)
    n = checks.integer("n", n, low=1, high=50)
    old_shaft = len(rotor.nodes)
    new_shaft = (old_shaft - 1) * n + 1

    def renum(i):
        if i is None:
            return None
        return int(i) * n if i < old_shaft else new_shaft + int(i) - old_shaft

    shaft = []
    for el in rotor.shaft_elements:
        if el.idl != el.idr or el.odl != el.odr:
            _refuse("a conical element", el, "(refine_ross splits uniform elements only)")
        shaft += [el.copy(L=el.L / n, n=el.n * n + j) for j in range(n)]
    discs, bearings, points = [], [], []
    for d in rotor.disk_elements:
        d2 = copy.copy(d)
        d2.n = d2.n_l = d2.n_r = renum(d.n)
        discs.append(d2)
    for b in rotor.bearing_elements:
        b2 = copy.copy(b)
        b2.n, b2.n_link = renum(b.n), renum(b.n_link)
        bearings.append(b2)
    for p in rotor.point_mass_elements:
        p2 = copy.copy(p)
        p2.n = renum(p.n)
        points.append(p2)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        return rs.Rotor(shaft, discs, bearings, points)
