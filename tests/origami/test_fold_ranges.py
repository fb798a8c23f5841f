"""A FOLD file's coordinates after ``scale``, and ``scale`` itself, lie within LENGTH_RANGE.

At 1e300 units the coordinates overflowed (numpy's warnings); at 1e-300 the faces had no area
("zero area", naming no scale).  Both are refused naming the coordinate or the extent and the scale.
"""

import json
import re
from pathlib import Path

import numpy as np
import pytest

from lasmp.origami import fold

DATA = Path(__file__).parents[1] / "data" / "fold"


def _two_triangles(coords):
    data = json.loads((DATA / "two_triangles_2d.fold").read_text())
    data["vertices_coords"] = coords
    return data


def test_fold_coordinates_beyond_length_range_are_refused_naming_the_coordinate_and_the_unit():
    with pytest.raises(ValueError, match=r"FOLD vertices_coords\[1\]: coordinate x = 1e\+300 units is 1e\+298 m "
                                         r"\(frame_unit 'cm', 0.01 m per unit\): the structure must lie within "
                                         r"lasmp.params.vocabulary.LENGTH_RANGE: every coordinate at most 1e\+09 m"):
        fold.read(_two_triangles([[0, 0], [1e300, 0], [5, 5], [5, -5]]))
    with pytest.raises(ValueError, match=r"FOLD vertices_coords: the structure's extent is 1e-302 m \(frame_unit "
                                         r"'cm', 0.01 m per unit\): .* an extent of at least 1e-09 m; give the scale="):
        fold.read(_two_triangles([[0, 0], [1e-300, 0], [5e-301, 5e-301], [5e-301, -5e-301]]))
    with pytest.raises(ValueError, match=r"coordinate x = 10 units is 1e\+10 m \(scale = 1e\+09 m per unit\)"):
        fold.read(_two_triangles([[0, 0], [10, 0], [5, 5], [5, -5]]), scale=1e9)


@pytest.mark.parametrize("scale", [1e300, 1e-300, 1e10, 1e-10])
def test_a_fold_scale_outside_length_range_is_refused(scale):
    with pytest.raises(ValueError, match=re.escape(f"scale = {scale!r} is out of range: must be a finite number > 0 "
                                                   "(metres per unit), from 1e-09 to 1e+09")):
        fold.read(DATA / "two_triangles_2d.fold", scale=scale)


def test_fold_structures_at_the_ends_of_length_range_are_read():
    # an extent of exactly 1 nm, and a coordinate of exactly 1e9 m
    small = fold.read(_two_triangles([[0, 0], [1, 0], [0.5, 0.5], [0.5, -0.5]]), scale=1e-9)
    assert np.ptp(small.nodes, axis=0).max() == 1e-9
    big = fold.read(_two_triangles([[0, 0], [1, 0], [0.5, 0.5], [0.5, -0.5]]), scale=1e9)
    assert np.abs(big.nodes).max() == 1e9
