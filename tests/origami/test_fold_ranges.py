"""A FOLD file's ``scale`` lies within LENGTH_RANGE, and its coordinates after ``scale`` within the
bounds of build_structure (MAX_COORDINATE, MIN_EXTENT), so that what lasmp writes it reads back.

At 1e300 units the coordinates overflowed (numpy's warnings); at 1e-300 the faces had no area
("zero area", naming no scale).  Both are refused naming the coordinate or the extent and the scale.
"""

import json
import re
from pathlib import Path

import numpy as np
import pytest

from lasmp.origami import fold, patterns
from lasmp.origami.structure import build_structure
from lasmp.params.origami import MAX_COORDINATE, MIN_EXTENT

DATA = Path(__file__).parents[1] / "data" / "fold"


def _two_triangles(coords):
    data = json.loads((DATA / "two_triangles_2d.fold").read_text())
    data["vertices_coords"] = coords
    return data


def test_fold_coordinates_beyond_the_structure_bounds_are_refused_naming_the_coordinate_and_the_unit():
    with pytest.raises(ValueError, match=r"FOLD vertices_coords\[1\]: coordinate x = 1e\+300 units is 1e\+298 m "
                                         r"\(frame_unit 'cm', 0.01 m per unit\): the structure must lie where "
                                         r"build_structure takes it \(lasmp.params.origami\): every coordinate at most "
                                         r"1e\+15 m"):
        fold.read(_two_triangles([[0, 0], [1e300, 0], [5, 5], [5, -5]]))
    with pytest.raises(ValueError, match=r"FOLD vertices_coords: the structure's extent is 1e-302 m \(frame_unit "
                                         r"'cm', 0.01 m per unit\): .* an extent of at least 1e-15 m; give the scale="):
        fold.read(_two_triangles([[0, 0], [1e-300, 0], [5e-301, 5e-301], [5e-301, -5e-301]]))
    with pytest.raises(ValueError, match=r"coordinate x = 1e\+07 units is 1e\+16 m \(scale = 1e\+09 m per unit\)"):
        fold.read(_two_triangles([[0, 0], [1e7, 0], [5e6, 5e6], [5e6, -5e6]]), scale=1e9)
    with pytest.raises(ValueError, match=r"the structure's extent is 5e-16 m \(scale = 1e-09 m per unit\)"):
        fold.read(_two_triangles([[0, 0], [5e-7, 0], [2.5e-7, 2.5e-7], [2.5e-7, -2.5e-7]]), scale=1e-9)


@pytest.mark.parametrize("scale", [1e300, 1e-300, 1e10, 1e-10])
def test_a_fold_scale_outside_length_range_is_refused(scale):
    with pytest.raises(ValueError, match=re.escape(f"scale = {scale!r} is out of range: must be a finite number > 0 "
                                                   "(metres per unit), from 1e-09 to 1e+09")):
        fold.read(DATA / "two_triangles_2d.fold", scale=scale)


def test_fold_structures_at_the_ends_of_the_structure_bounds_are_read_and_built():
    # an extent of exactly 1e-15 m, and a coordinate of exactly 1e15 m: what build_structure takes
    small = fold.read(_two_triangles([[0, 0], [1e-6, 0], [5e-7, 5e-7], [5e-7, -5e-7]]), scale=1e-9)
    assert np.ptp(small.nodes, axis=0).max() == MIN_EXTENT
    big = fold.read(_two_triangles([[0, 0], [1e6, 0], [5e5, 5e5], [5e5, -5e5]]), scale=1e9)
    assert np.abs(big.nodes).max() == MAX_COORDINATE
    for pattern in (small, big):
        build_structure(pattern.nodes, pattern.panels, [(0, 1, 1, 1)], mu=1e6)  # (raises if the bounds ever part)


def test_a_pattern_lasmp_builds_from_the_largest_lengths_reads_back_from_its_fold_file(tmp_path):
    # BeelzeN's arms of 1e9 m (the top of LENGTH_RANGE) put its nodes 2e9 m out: written, then read
    problem = patterns.beelze_n(R1=1e9, R2=1e9, R3=1e9)
    assert np.abs(problem.structure.nodes).max() > 1e9
    fold.write(tmp_path / "big.fold", problem)
    again = fold.read(tmp_path / "big.fold").problem()
    np.testing.assert_allclose(again.structure.nodes, problem.structure.nodes, rtol=1e-15, atol=0)
