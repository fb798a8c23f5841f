"""lasmp — parameter studies of light-activated shape-memory polymers (LASMPs).

Two families of problems from Cehula's thesis: inflation of hollow cylinders and
balls (:mod:`lasmp.inflation`) and light-reactive bar-and-hinge origami
(:mod:`lasmp.origami`).
"""

__version__ = "0.1.0"
