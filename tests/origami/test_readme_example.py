"""The origami example handed to the README runs and prints what it says."""

import contextlib
import io

EXAMPLE = '''
from lasmp.origami import patterns, shape_memory_cycle

bird = patterns.bird()                 # thesis §4.2 with Table 4.1 defaults
result = shape_memory_cycle(bird)      # load ε 0 → 1, irradiate (K* = 2 N), unload ε 1 → 0
h = result.history                     # xarray.Dataset over `step`
loaded = h.response[h.phase == 0][-1].item()
print(result.status, round(loaded, 6), round(h.response[-1].item(), 6), h.response.attrs["units"])

tower = shape_memory_cycle(patterns.kresling(layers=6), Kstar=4.0)
print(tower.status, tower.nodes_temporary.shape)
'''


def test_readme_origami_example():
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        exec(compile(EXAMPLE, "README", "exec"), {})
    assert out.getvalue().splitlines() == ["0 135.0 90.0 degree", "0 (72, 3)"]
