"""Rotor model: shaft sections, rigid discs, mesh and global matrices.

Notebook: 03_rotor_model.ipynb
"""
from dataclasses import dataclass

import numpy as np

from . import checks
from .elastic import STEEL, Material
from .element import NDOF_NODE, ShaftElement, TimoshenkoElement, cowper_shear_coefficient, disc_matrices

POSITION_TOL = 1e-9  #: m, tolerance for "a node at this position"


MAX_ELEMENTS = 500  #: largest element count of a Rotor [-] (4004 DOFs; dense M, K, G of 128 MB each)
MIN_ELEMENT_LENGTH = 1e-6  #: m, shortest element (forced nodes closer than this are an input error)


def _material_fields(obj, kind, fields):
    """Fill the material constants of a ShaftSection / Disc from ``material`` or the steel default."""
    mat = obj.material
    given = [f for f in fields if getattr(obj, f) is not None]
    if mat is not None:
        checks.instance("material", mat, Material, "a rotorlib.Material (e.g. rotorlib.STEEL)")
        if given:
            checks.error(f"{kind}: give material or {', '.join(fields)}, not both; got material={mat.name!r} and "
                         f"{', '.join(f'{f}={getattr(obj, f)!r}' for f in given)}")
        values = {"E": mat.E, "poisson": mat.poisson, "density": mat.density}
    else:
        values = {f: getattr(obj, f) if getattr(obj, f) is not None else getattr(STEEL, f) for f in fields}
    return values


@dataclass(frozen=True)
class ShaftSection:
    """A uniform shaft section.

    Parameters
    ----------
    length : float
        Section length [m], in [1e-9, 1e3].
    outer_diameter : float
        Outer diameter [m], in [1e-9, 1e3].
    inner_diameter : float
        Bore [m], 0 <= inner < outer (default 0, solid).
    E : float, optional
        Young's modulus [Pa], > 0 (default: from ``material``, else steel's 210 GPa).
    poisson : float, optional
        Poisson's ratio [-], in (-1, 0.5) (default: from ``material``, else 0.3).
    density : float, optional
        Density [kg/m^3], > 0 (default: from ``material``, else 7850).
    material : Material, optional
        Structural material (:class:`rotorlib.Material`); give it or E / poisson / density.

    Examples
    --------
    >>> from rotorlib import Material
    >>> s = ShaftSection(length=0.5, outer_diameter=0.05)                  # steel by default
    >>> s.E, s.poisson, s.density
    (210000000000.0, 0.3, 7850.0)
    >>> alu = Material(E=70e9, poisson=0.33, density=2700.0, name="aluminium")
    >>> round(ShaftSection(0.5, 0.05, material=alu).shear_modulus / 1e9, 2)   # GPa
    26.32

    Notebook: 03_rotor_model.ipynb
    """

    length: float
    outer_diameter: float
    inner_diameter: float = 0.0
    E: float | None = None
    poisson: float | None = None
    density: float | None = None
    material: Material | None = None

    def __post_init__(self):
        values = _material_fields(self, "ShaftSection", ("E", "poisson", "density"))
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        set_("length", checks.positive_scalar("length", self.length, "m"))
        set_("outer_diameter", checks.positive_scalar("outer_diameter", self.outer_diameter, "m"))
        set_("inner_diameter", checks.nonnegative_scalar("inner_diameter", self.inner_diameter, "m"))
        if self.inner_diameter >= self.outer_diameter:
            checks.fail("inner_diameter", "m", f"be < outer_diameter = {self.outer_diameter!r} m",
                        repr(self.inner_diameter))
        set_("E", checks.positive_scalar("E", values["E"], "Pa"))
        set_("poisson", checks.in_range("poisson", values["poisson"], "-", -1.0, 0.5))
        set_("density", checks.positive_scalar("density", values["density"], "kg/m^3"))
        lo, hi = checks.LIMITS["m^2"]
        if not lo <= self.area <= hi:
            checks.fail("ShaftSection area", "m^2", f"be in [{lo!r}, {hi!r}] (pi (outer_diameter^2 - "
                        "inner_diameter^2) / 4: a wall this thin or a section this large is outside the model)",
                        repr(self.area))
        if self.material is None:
            set_("material", Material(E=self.E, density=self.density, poisson=self.poisson,
                                      name="steel" if (self.E, self.poisson, self.density) ==
                                      (STEEL.E, STEEL.poisson, STEEL.density) else "material"))

    @property
    def area(self):
        """Cross-section area [m^2]."""
        return float(np.pi * (self.outer_diameter ** 2 - self.inner_diameter ** 2) / 4)

    @property
    def inertia(self):
        """Diametral second moment of area [m^4]."""
        return float(np.pi * (self.outer_diameter ** 4 - self.inner_diameter ** 4) / 64)

    @property
    def shear_modulus(self):
        """G = E / (2 (1 + nu)) [Pa]."""
        return self.E / (2 * (1 + self.poisson))

    @property
    def kappa(self):
        """Cowper's shear coefficient [-]."""
        return cowper_shear_coefficient(self.poisson, self.inner_diameter / self.outer_diameter)


@dataclass(frozen=True)
class Disc:
    """Rigid disc (optionally with a bore).

    Parameters
    ----------
    position : float
        Axial position [m] (a node is forced there when the mesh is built from ``n_elements``).
    outer_diameter : float
        [m], in [1e-9, 1e3].
    thickness : float
        [m], in [1e-9, 1e3].
    density : float, optional
        [kg/m^3], > 0 (default: from ``material``, else steel's 7850).
    inner_diameter : float
        Bore [m], 0 <= bore < outer (default 0).
    material : Material, optional
        Structural material (only its density is used); give it or ``density``.

    Mass m = rho pi (R^2 - Ri^2) t, polar Ip = m (R^2 + Ri^2)/2, diametral
    Id = m (3 (R^2 + Ri^2) + t^2) / 12.

    Examples
    --------
    >>> d = Disc(position=0.25, outer_diameter=0.2, thickness=0.02)
    >>> round(d.mass, 3), round(d.Ip, 5)        # kg, kg m^2
    (4.932, 0.02466)

    Notebook: 03_rotor_model.ipynb
    """

    position: float
    outer_diameter: float
    thickness: float
    density: float | None = None
    inner_diameter: float = 0.0
    material: Material | None = None

    def __post_init__(self):
        values = _material_fields(self, "Disc", ("density",))
        set_ = lambda k, v: object.__setattr__(self, k, v)  # noqa: E731 (frozen dataclass)
        set_("position", checks.real_scalar("position", self.position, "m"))
        set_("outer_diameter", checks.positive_scalar("outer_diameter", self.outer_diameter, "m"))
        set_("thickness", checks.positive_scalar("thickness", self.thickness, "m"))
        set_("density", checks.positive_scalar("density", values["density"], "kg/m^3"))
        set_("inner_diameter", checks.nonnegative_scalar("inner_diameter", self.inner_diameter, "m"))
        if self.inner_diameter >= self.outer_diameter:
            checks.error(f"inner_diameter [m] of the disc must be < outer_diameter = {self.outer_diameter!r} m; "
                         f"got {self.inner_diameter!r}")
        lo, hi = checks.LIMITS["kg"]
        if not lo <= self.mass <= hi:
            checks.fail("Disc mass", "kg", f"be in [{lo!r}, {hi!r}] (rho pi (R^2 - Ri^2) t from density, diameters "
                        "and thickness)", repr(self.mass))

    @property
    def mass(self):
        """Disc mass [kg]."""
        R, Ri = self.outer_diameter / 2, self.inner_diameter / 2
        return self.density * np.pi * (R ** 2 - Ri ** 2) * self.thickness

    @property
    def Ip(self):
        """Polar moment of inertia [kg m^2]."""
        R, Ri = self.outer_diameter / 2, self.inner_diameter / 2
        return self.mass * (R ** 2 + Ri ** 2) / 2

    @property
    def Id(self):
        """Diametral moment of inertia [kg m^2]."""
        R, Ri = self.outer_diameter / 2, self.inner_diameter / 2
        return self.mass * (3 * (R ** 2 + Ri ** 2) + self.thickness ** 2) / 12


def _distribute(points, n_elements):
    """Split the intervals between mandatory points into n_elements elements (greedy on length)."""
    lengths = np.diff(points)
    counts = np.ones(len(lengths), dtype=int)
    if n_elements < len(lengths):
        checks.fail("n_elements", "-", f"be >= {len(lengths)} (one per interval between forced nodes)",
                    repr(n_elements))
    for _ in range(n_elements - len(lengths)):
        counts[np.argmax(lengths / counts)] += 1
    ends = [points[0]]
    for a, b, c in zip(points[:-1], points[1:], counts):
        ends.extend(list(a + (b - a) * np.arange(1, c + 1) / c))
    return np.array(ends)


def _positions(name, value):
    """A scalar or 1-D sequence of finite axial positions [m] -> 1-D float array (may be empty)."""
    if value is None:
        return np.zeros(0)
    if isinstance(value, (str, bytes)):
        checks.fail(name, "m", "be a position or a sequence of positions", repr(value), kind=checks.InputTypeError)
    arr = np.atleast_1d(checks.finite(name, list(value) if isinstance(value, (tuple, set)) else value, "m"))
    if arr.ndim != 1:
        checks.fail(name, "m", "be a position or a 1-D sequence of positions", f"shape {arr.shape}")
    return arr.astype(float)


class Rotor:
    """Finite-element rotor: shaft sections end to end from y = 0, rigid discs, a mesh.

    Parameters
    ----------
    sections : sequence of ShaftSection
        Placed end to end starting at y = 0.
    discs : sequence of Disc
        Rigid discs; each must sit on a node (forced when the mesh comes from ``n_elements``).
    element_ends : array_like, optional
        Element end positions [m], increasing, from 0 to the shaft length. Section changes
        and ``nodes_at`` are added if missing. Each element gets a midpoint node.
    n_elements : int, optional
        Element count (1 .. :data:`MAX_ELEMENTS`) instead of ``element_ends``: nodes are forced at
        section changes, disc positions and ``nodes_at``; the rest is split to even out element
        lengths.
    nodes_at : sequence of float, optional
        Positions [m] that must be element ends (supports, probes, unbalances). Optional:
        :class:`rotorlib.RotorSystem` adds the nodes its supports, unbalances and probes need
        (:meth:`with_nodes_at`).
    shear_points : int
        2 (reduced, default) or 3 (full) Gauss points for the shear energy of the default element.
    element : ShaftElement, optional
        The shaft element (:class:`rotorlib.element.ShaftElement`): its nodes per element, its
        DOFs per node and its ``matrices(length, section)``. Default: the 3-node Timoshenko
        element, ``TimoshenkoElement(shear_points)``; give ``shear_points`` to the element instead
        when you pass one.

    Attributes
    ----------
    M, K : ndarray (n_dof, n_dof)
        Mass [kg, kg m^2] and stiffness [N/m, N m/rad] matrices.
    G : ndarray (n_dof, n_dof)
        Gyroscopic matrix per unit spin [kg m^2] (skew-symmetric); the gyroscopic damping
        matrix at spin Omega is Omega G.
    nodes : ndarray (n_nodes,)
        Node positions [m] (element ends and, for the default element, midpoints); 4 DOFs per node
        (u, w, theta, psi): :meth:`node_dofs`, :attr:`n_dofs_per_node`.

    Examples
    --------
    >>> rotor = Rotor([ShaftSection(length=1.0, outer_diameter=0.05)],
    ...               [Disc(position=0.5, outer_diameter=0.2, thickness=0.03)], n_elements=4)
    >>> rotor.n_elements, rotor.n_nodes, rotor.n_dof
    (4, 9, 36)
    >>> round(rotor.mass, 2)                                  # kg: shaft 15.41 + disc 7.40
    22.81
    >>> rotor.node_at(0.5)
    4
    >>> rotor.with_nodes_at([0.1, 0.9]).element_ends.round(3).tolist()
    [0.0, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0]
    >>> rotor.n_dofs_per_node, rotor.node_dofs(4).tolist()     # node 4: (u, w, theta, psi)
    (4, [16, 17, 18, 19])

    Notebook: 03_rotor_model.ipynb
    """

    def __init__(self, sections, discs=(), element_ends=None, n_elements=None, nodes_at=(), shear_points=2,
                 element=None):
        self.sections = checks.sequence("sections", sections, "ShaftSection objects")
        if not self.sections:
            checks.error("sections must hold at least one ShaftSection")
        for s in self.sections:
            checks.instance("sections", s, ShaftSection, "ShaftSection objects")
        self.discs = checks.sequence("discs", discs, "Disc objects")
        for d in self.discs:
            checks.instance("discs", d, Disc, "Disc objects")
        if not isinstance(shear_points, (int, np.integer)) or isinstance(shear_points, (bool, np.bool_)) \
                or shear_points not in (1, 2, 3):
            checks.fail("shear_points", "-", "be 1, 2 or 3", checks.describe(shear_points))
        if element is None:
            element = TimoshenkoElement(shear_points)
        else:
            checks.instance("element", element, ShaftElement, "a rotorlib.element.ShaftElement")
            if shear_points != 2:
                checks.error(f"shear_points applies to the default element only; give it to the element instead "
                             f"(got shear_points={shear_points!r} with element={element!r})")
            shear_points = getattr(element, "shear_points", shear_points)
        self.element = element.check()
        self.section_ends = np.concatenate([[0.0], np.cumsum([s.length for s in self.sections])])
        self.length = float(self.section_ends[-1])
        nodes_at = _positions("nodes_at", nodes_at)
        for y in nodes_at:
            self._check_on_shaft("nodes_at", y)
        for d in self.discs:
            self._check_on_shaft("disc position", d.position)
        if element_ends is not None and n_elements is not None:
            checks.error("give element_ends or n_elements, not both")
        if element_ends is None:
            if n_elements is None:
                checks.error("give element_ends [m] or n_elements [-]")
            n_el = checks.integer("n_elements", n_elements, low=1, high=MAX_ELEMENTS)
            forced = np.unique(np.concatenate([self.section_ends, nodes_at, [d.position for d in self.discs]]))
            forced = forced[np.concatenate([[True], np.diff(forced) > POSITION_TOL])]
            ends = _distribute(forced, n_el)
        else:
            ends = np.asarray(checks.finite("element_ends", element_ends, "m"), dtype=float)
            if ends.ndim != 1 or len(ends) < 2 or np.any(np.diff(ends) <= 0):
                checks.fail("element_ends", "m", "be a strictly increasing 1-D array with >= 2 entries",
                            checks.describe(element_ends))
            if abs(ends[0]) > POSITION_TOL or abs(ends[-1] - self.length) > POSITION_TOL:
                checks.fail("element_ends", "m", f"run from 0 to the shaft length {self.length!r} m",
                            f"{float(ends[0])!r} .. {float(ends[-1])!r}")
            ends = np.unique(np.concatenate([ends, self.section_ends, nodes_at]))
        # merge points closer than the tolerance
        keep = np.concatenate([[True], np.diff(ends) > POSITION_TOL])
        ends = ends[keep]
        if len(ends) - 1 > MAX_ELEMENTS:
            checks.fail("element_ends", "m", f"define at most {MAX_ELEMENTS} elements (with the forced nodes)",
                        f"{len(ends) - 1} elements")
        short = np.diff(ends) < MIN_ELEMENT_LENGTH
        if short.any():
            j = int(np.flatnonzero(short)[0])
            checks.fail("element_ends", "m", f"give elements at least {MIN_ELEMENT_LENGTH!r} m long (nodes closer "
                                             "than that -- section ends, discs, nodes_at -- are an input error)",
                        f"{float(ends[j])!r} and {float(ends[j + 1])!r}")
        self.element_ends = ends
        self.n_elements = len(self.element_ends) - 1
        mids = (self.element_ends[:-1] + self.element_ends[1:]) / 2
        a, b = self.element_ends[:-1], self.element_ends[1:]
        per = self.element.n_nodes - 1                      # nodes each element adds
        self.nodes = np.empty(per * self.n_elements + 1)
        self.nodes[0::per] = self.element_ends
        for k, f in enumerate(self.element.node_fractions[1:-1], start=1):
            self.nodes[k::per] = (1.0 - f) * a + f * b      # f = 1/2: exactly (a + b) / 2
        self.n_nodes = len(self.nodes)
        self.n_dof = self.n_dofs_per_node * self.n_nodes
        self.shear_points = shear_points
        self.element_sections = [self._section_at(m) for m in mids]
        for d in self.discs:
            self.node_at(d.position, what="disc position")
        self._assemble()

    # ------------------------------------------------------------------ mesh queries
    def _check_on_shaft(self, name, y):
        y = checks.real_scalar(name, y, "m")
        if y < -POSITION_TOL or y > self.length + POSITION_TOL:
            checks.fail(name, "m", f"be on the shaft, in [0, {self.length!r}]", repr(y))
        return y

    def _section_at(self, y):
        i = np.searchsorted(self.section_ends, y) - 1
        return self.sections[min(max(i, 0), len(self.sections) - 1)]

    def has_node_at(self, y):
        """True if the mesh has a node (element end or midpoint) at position y [m] (within 1e-9 m)."""
        y = self._check_on_shaft("position", y)
        return bool(np.min(np.abs(self.nodes - y)) <= POSITION_TOL)

    def node_at(self, y, what="position"):
        """Index of the node at position y [m]; ValueError if the mesh has no node there."""
        y = self._check_on_shaft(what, y)
        i = int(np.argmin(np.abs(self.nodes - y)))
        if abs(self.nodes[i] - y) > POSITION_TOL:
            hint = ("list it in RotorSystem(..., probes=[...])" if what.startswith("probe") else
                    "add it to nodes_at or element_ends, or let RotorSystem add it (add_nodes=True)")
            checks.fail(what, "m", f"be at a node of the mesh (nearest node {i} at {float(self.nodes[i])!r} m; "
                                   f"{hint})", repr(y))
        return i

    def with_nodes_at(self, positions, names=None):
        """This rotor, or a copy meshed with nodes also at ``positions`` [m].

        Every element end and midpoint is kept; an element containing a new position is split
        there (so the mesh only gains elements). Positions already at a node change nothing and
        the rotor itself is returned.

        Parameters
        ----------
        positions : float or sequence of float
            Axial positions [m] on the shaft, in [0, length]; each at a node already or at least
            1e-6 m (:data:`MIN_ELEMENT_LENGTH`) from every element end.
        names : sequence of str, optional
            What each position is, for error messages (default ``positions[i]``).

        Returns
        -------
        Rotor

        Notebook: 03_rotor_model.ipynb
        """
        pts = _positions("positions", positions)
        names = [f"positions[{i}]" for i in range(len(pts))] if names is None else list(names)
        missing, taken = [], list(self.element_ends)
        for name, y in zip(names, (self._check_on_shaft(n, p) for n, p in zip(names, pts))):
            if np.min(np.abs(self.nodes - y)) <= POSITION_TOL or any(abs(y - m) <= POSITION_TOL for m in missing):
                continue
            near = min(taken, key=lambda e: abs(e - y))
            if abs(near - y) < MIN_ELEMENT_LENGTH:
                checks.fail(name, "m", f"be at a node or at least {MIN_ELEMENT_LENGTH!r} m from one (the element "
                                       f"end at {float(near)!r} m would leave a shorter element)", repr(y))
            missing.append(y)
            taken.append(y)
        if not missing:
            return self
        ends = np.unique(np.concatenate([self.element_ends, missing]))
        return Rotor(self.sections, self.discs, element_ends=ends, element=self.element)

    @property
    def n_dofs_per_node(self) -> int:
        """DOFs per node [-]: 4, (u, w, theta, psi) in that order (:meth:`node_dofs`)."""
        return NDOF_NODE

    def node_dofs(self, node: int) -> np.ndarray:
        """Global DOF indices (u, w, theta, psi) of ``node``, int array (4,): the one place the layout lives.

        u, w are the translations along x, z [m]; theta, psi the rotations about x, z [rad].

        Examples
        --------
        >>> r = Rotor([ShaftSection(length=1.0, outer_diameter=0.05)], n_elements=2)
        >>> r.node_dofs(2).tolist(), r.translation_dofs(2).tolist()
        ([8, 9, 10, 11], [8, 9])

        Notebook: 03_rotor_model.ipynb
        """
        node = checks.integer("node", node, 0, self.n_nodes - 1)
        return NDOF_NODE * node + np.arange(NDOF_NODE)

    def translation_dofs(self, node: int) -> np.ndarray:
        """Global DOF indices (u, w) of ``node`` (where supports, unbalances and probes act), int array (2,).

        Examples
        --------
        >>> r = Rotor([ShaftSection(length=1.0, outer_diameter=0.05)], n_elements=1)
        >>> [r.translation_dofs(n).tolist() for n in range(r.n_nodes)]
        [[0, 1], [4, 5], [8, 9]]

        Notebook: 03_rotor_model.ipynb
        """
        return self.node_dofs(node)[:2]

    def dof(self, node, direction):
        """Global DOF index of ``direction`` in {'u','w','theta','psi'} (or 0..3) at ``node``."""
        names = {"u": 0, "w": 1, "theta": 2, "psi": 3}
        if isinstance(direction, str) and direction in names:
            k = names[direction]
        elif isinstance(direction, (int, np.integer)) and not isinstance(direction, (bool, np.bool_)) \
                and 0 <= direction <= 3:
            k = int(direction)
        else:
            checks.fail("direction", None, "be 'u', 'w', 'theta', 'psi' or 0..3", checks.describe(direction))
        node = checks.integer("node", node, 0, self.n_nodes - 1)
        return NDOF_NODE * node + int(k)

    # ------------------------------------------------------------------ assembly
    def _assemble(self):
        n = self.n_dof
        M, K, G1 = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
        nd = self.n_dofs_per_node
        per, size = nd * (self.element.n_nodes - 1), nd * self.element.n_nodes   # DOFs an element adds, holds
        for e, sec in enumerate(self.element_sections):
            L = self.element_ends[e + 1] - self.element_ends[e]
            me, ke, ge = self.element.matrices(L, sec)
            for what, X in (("M", me), ("K", ke), ("G", ge)):
                if np.shape(X) != (size, size):
                    checks.fail(f"{type(self.element).__name__}.matrices(...) {what}", None, f"have shape ({size}, "
                                f"{size}) ({self.element.n_nodes} nodes x {nd} DOFs)", str(np.shape(X)))
            s = slice(per * e, per * e + size)
            M[s, s] += me
            K[s, s] += ke
            G1[s, s] += ge
        for d in self.discs:
            i = self.node_at(d.position, what="disc position")
            md, gd = disc_matrices(d.mass, d.Id, d.Ip)
            s = self.node_dofs(i)[:, None], self.node_dofs(i)
            M[s] += md
            G1[s] += gd
        self.M, self.K, self.G = M, K, G1

    @property
    def mass(self):
        """Total mass [kg] (shaft and discs)."""
        shaft = sum(sec.density * sec.area * (self.element_ends[e + 1] - self.element_ends[e])
                    for e, sec in enumerate(self.element_sections))
        return float(shaft + sum(d.mass for d in self.discs))

    def gravity_load(self, g=None):
        """Consistent weight load vector [N] (gravity along -z) on the rotor DOFs."""
        from .units import GRAVITY
        g = GRAVITY if g is None else checks.nonnegative_scalar("g", g, "m/s^2")
        acc = np.zeros(self.n_dof)
        acc[1::self.n_dofs_per_node] = -g          # the w DOF of every node
        return self.M @ acc

    def __repr__(self):
        return (f"Rotor(length={self.length:.4g} m, {self.n_elements} elements, {self.n_nodes} nodes, "
                f"{len(self.discs)} discs, mass={self.mass:.4g} kg)")
