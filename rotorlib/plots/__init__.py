"""Drawing primitives shared by the figures: amplitude/phase axes, Campbell branches, rotor meshes,
material curves, schematics. Each returns matplotlib objects and never shows; the paper's figures,
one function per figure, are in :mod:`rotorlib.paper.figures`.

Units at the edge: speeds in rpm, amplitudes in um, frequencies in Hz (via rotorlib.units).
"""
