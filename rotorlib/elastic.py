"""Structural (linear elastic, isotropic) material of shafts and discs.

The viscoelastic sheet material of the supports is :class:`rotorlib.viscoelastic.FractionalMaterial`;
this module holds the elastic one: Young's modulus E, shear modulus G or Poisson's ratio nu
(G = E / (2 (1 + nu))) and density rho.

Notebook: 03_rotor_model.ipynb
"""
from dataclasses import dataclass

from . import checks


@dataclass(frozen=True, init=False)
class Material:
    """Isotropic linear-elastic material: E, G or nu, rho (SI units).

    Parameters
    ----------
    E : float
        Young's modulus [Pa], > 0.
    density : float
        Density rho [kg/m^3], > 0.
    G : float, optional
        Shear modulus [Pa]; gives nu = E / (2 G) - 1, which must lie in (-1, 0.5).
    poisson : float, optional
        Poisson's ratio nu [-], in (-1, 0.5). Give ``G`` or ``poisson``, not both; with neither,
        nu = 0.3.
    name : str
        Label.

    Attributes
    ----------
    E, G, poisson, density : float
        All four constants, consistent (G = E / (2 (1 + nu))).

    Examples
    --------
    >>> steel = Material.steel()
    >>> steel.E, steel.poisson, steel.density
    (210000000000.0, 0.3, 7850.0)
    >>> round(steel.G / 1e9, 2)                    # GPa
    80.77
    >>> aluminium = Material(E=70e9, G=26e9, density=2700.0, name="aluminium")
    >>> round(aluminium.poisson, 4)
    0.3462
    >>> Material(E=210e9, G=50e9, density=7850.0)          # nu = 1.1
    Traceback (most recent call last):
    ...
    ValueError: G [Pa] must be > E / 3 = 70000000000.0 Pa so that poisson = E / (2 G) - 1 lies in (-1, 0.5); got 50000000000.0

    Notebook: 03_rotor_model.ipynb
    """

    E: float
    G: float
    poisson: float
    density: float
    name: str

    def __init__(self, E: float, density: float, G: float | None = None, poisson: float | None = None,
                 name: str = "material") -> None:
        E = checks.positive_scalar("E", E, "Pa")
        rho = checks.positive_scalar("density", density, "kg/m^3")
        if G is not None and poisson is not None:
            checks.error("give G [Pa] or poisson [-], not both (they are tied by G = E / (2 (1 + poisson)))")
        if G is not None:
            G = checks.positive_scalar("G", G, "Pa")
            nu = E / (2.0 * G) - 1.0
            if not -1.0 < nu < 0.5:
                checks.fail("G", "Pa", f"be > E / 3 = {E / 3.0!r} Pa so that poisson = E / (2 G) - 1 lies in "
                                       f"(-1, 0.5)", repr(G))
        else:
            nu = 0.3 if poisson is None else checks.in_range("poisson", poisson, "-", -1.0, 0.5)
            G = E / (2.0 * (1.0 + nu))
        if not isinstance(name, str):
            checks.fail("name", None, "be a str", type(name).__name__, kind=checks.InputTypeError)
        for k, v in (("E", E), ("G", G), ("poisson", nu), ("density", rho), ("name", name)):
            object.__setattr__(self, k, v)

    @classmethod
    def steel(cls) -> "Material":
        """Structural steel: E = 210 GPa, nu = 0.3, rho = 7850 kg/m^3 (the workbook's default).

        Notebook: 03_rotor_model.ipynb
        """
        return cls(E=210e9, density=7850.0, poisson=0.3, name="steel")


STEEL = Material.steel()  #: the default shaft and disc material (210 GPa, nu = 0.3, 7850 kg/m^3)
