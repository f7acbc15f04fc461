"""rotorlib's speed benchmark, one package: ``python -m rotorlib.bench [--sections ...]``.

Layout:

* :mod:`~rotorlib.bench.timing` -- the one timer (:func:`timed`, :func:`median_time`, :func:`stats`)
  and the one time formatter (:func:`format_seconds`) of the library;
* :mod:`~rotorlib.bench.environment` -- the machine a run measured (BLAS, threads, CPU);
* :mod:`~rotorlib.bench.registry` -- the sections and how they are found;
  :mod:`~rotorlib.bench.cli` -- the command line;
* the general sections, here: :mod:`~rotorlib.bench.general` (a 324-DOF general rotor) and
  :mod:`~rotorlib.bench.fit` (fitting a material to DMA data);
* the paper's sections (``paper``, ``stability``, ``service``, ``time``, ``browser``), registered by
  :mod:`rotorlib.paper.bench`.

Notebook: 07_gep_response.ipynb
"""
from .cli import main
from .environment import environment, format_environment
from .registry import Options, Section, register, section_names, sections
from .timing import format_seconds, median_time, stats, timed

__all__ = ["Options", "Section", "environment", "format_environment", "format_seconds", "main", "median_time",
           "register", "section_names", "sections", "stats", "timed"]
