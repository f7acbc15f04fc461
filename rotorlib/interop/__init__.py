"""Bridges between rotorlib and other rotordynamics tools.

* :mod:`rotorlib.interop.ross` -- ROSS (ross-rotordynamics 2.3), both ways: :func:`~rotorlib.interop.ross.from_ross`
  and :func:`~rotorlib.interop.ross.to_ross`. ROSS is an optional extra (``pip install rotorlib[ross]``);
  importing this package does not import ROSS.

Notebook: 18_ross_bridge.ipynb
"""
