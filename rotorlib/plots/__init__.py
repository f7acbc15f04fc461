"""The general library's plots and the drawing primitives the figures share: amplitude/phase axes,
Campbell branches, rotor meshes, material curves and DMA fits (:mod:`~rotorlib.plots.fit`), run-up
envelopes, waterfalls and orbits (:mod:`~rotorlib.plots.time`), schematics. Each returns matplotlib
objects and never shows. The workbook's figures -- the paper's (Figs. 1-12), the stability figures
beyond it (13-14), the design-for-service and explorer figures -- are in :mod:`rotorlib.paper.figures`.

Units at the edge: speeds in rpm, amplitudes in um, frequencies in Hz (via rotorlib.units).
"""
