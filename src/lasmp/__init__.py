"""lasmp — parameter studies of light-activated shape-memory polymers (LASMPs).

A LASMP keeps a temporary shape when it is deformed and irradiated with UV light: the light
builds a second polymer network that is stress-free in the deformed state; light of another
wavelength cleaves it and the body returns to its original shape.  lasmp computes how that
temporary shape depends on the deformation during irradiation, the irradiation time, the
light's attenuation and the strength of the light-made network — the problems of J. Cehula's
thesis *Deformations of light activated shape memory polymers* and beyond.

Entry points, per geometry (SI units; every parameter may be a NumPy array, arrays broadcast):

* hollow cylinder and ball (:mod:`lasmp.inflation`):
  ``temporary_radius(geometry, **params)`` and ``temporary_radius_result`` (per-point status
  and error), ``pressure_difference(geometry, ri)``, ``alpha_profile(geometry, depth)``, and the
  whole cycle: ``recovered_radius(geometry, T_recovery=...)`` and ``recovered_radius_result``
  (fixity and recovery ratios);
* the strip (:mod:`lasmp.strip`): ``temporary_shape`` / ``temporary_shape_result`` (curvature
  and photo-fixed stretch of a strip lit from one face), ``recovered_shape`` /
  ``recovered_shape_result`` (recovery by cleaving light);
* origami whose folds (and panels) react to light (:mod:`lasmp.origami`):
  ``shape_memory_cycle(patterns.bird())`` and the other registered patterns
  (``lasmp.origami.patterns.PATTERNS``), ``follow_path`` for one equilibrium path;
* scenes (:class:`lasmp.scene.Scene`): which effects a computation includes — light source,
  attenuation, photochemistry, the recovery light, which origami families react to light;
* studies (:mod:`lasmp.studies`): the kinds of parameter study the Snakemake pipeline runs
  (``make run``; one YAML file per study in config/sweeps/); their stores are labelled xarray
  Datasets in results/<study>.h5, opened lazily by ``lasmp.open_study(name)``.

The vocabulary of parameters (names, units, defaults, ranges) is :mod:`lasmp.params.vocabulary`;
solver status codes are explained in :mod:`lasmp.status`.  Documentation: the README (how to
run and query), docs/architecture.md (the design: the flow, one module per concern, the
registries and how to extend each).

Example::

    >>> from lasmp.inflation import temporary_radius
    >>> round(float(temporary_radius("cylinder")), 10)    # thesis defaults, inner radius (m)
    0.0528724373
"""

__version__ = "0.2.0"


def open_study(name_or_path, results="results", *, lazy=True):
    """A study's combined store as a lazily read, dask-backed :class:`xarray.Dataset`.

    ``name_or_path``: a study's name (``"ri_vs_T"`` → ``results/ri_vs_T.h5``) or a store's path;
    ``lazy=False`` reads it whole into memory (no dask); see :func:`lasmp.streaming.open_study`.
    """
    from lasmp.streaming import open_study as _open

    return _open(name_or_path, results, lazy=lazy)
