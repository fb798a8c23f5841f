"""Every figure a study's sweep calls for can be drawn: a swept parameter of one value, a swept
parameter the figure reads at its middle value (a figure that fails fails the study's draw job and
leaves the run failed, though its store is kept)."""

import matplotlib
import pytest

import lasmp
from lasmp import plots, studies

matplotlib.use("Agg")

CASES = {
    "one_sigma0": {"kind": "temporary_radius", "geometry": "cylinder", "model": "general",
                   "sweep": {"T": [60.0, 600.0], "sigma0": [5000.0]}},
    "one_T": {"kind": "shape_memory_cycle", "geometry": "cylinder", "model": "general",
              "sweep": {"T": [600.0], "T_recovery": [600.0, 6000.0]}},
    "one_T_recovery": {"kind": "shape_memory_cycle", "geometry": "cylinder", "model": "general",
                       "sweep": {"T": [60.0, 600.0], "T_recovery": [600.0]}},
    "Rbar_i_swept": {"kind": "shape_memory_cycle", "geometry": "cylinder", "model": "general",
                     "sweep": {"Rbar_i": [0.06, 0.09], "T_recovery": [600.0, 1.0e4]}},
    "stretch_swept": {"kind": "strip_cycle", "model": "general", "face": "front",
                      "program": [{"stretch": "stretch", "T": 300.0, "face": "front"},
                                  {"stretch": "stretch", "T": "T", "face": "back"}],
                      "sweep": {"stretch": [1.2, 2.0], "T": [60.0, 600.0], "T_recovery": [600.0, 1.0e4]}},
}


@pytest.mark.parametrize("name", sorted(CASES))
def test_every_figure_of_the_study_draws(name, tmp_path):
    study = studies.plan_study(name, CASES[name])
    ds = lasmp.open_study(studies.compute(study, tmp_path), lazy=False)  # (checked as a study store)
    specs = studies.figure_specs({name: study})
    assert specs
    for stem, spec in specs.items():
        fig = plots.draw(ds, spec)
        plots.save(fig, tmp_path / f"{stem}.png")
        assert (tmp_path / f"{stem}.png").read_bytes()[:4] == b"\x89PNG"
    # a parameter swept over one value is no dimension a figure runs along: no map over it
    assert not any(stem.endswith("_ratios") for stem in specs) or len(study.sweep_dims) == 2


def test_a_map_over_one_value_is_refused_when_planned():
    with pytest.raises(ValueError, match=r"study 'pm': kind 'pressure_map' maps over ri and 'T': sweep.T needs two "
                                         r"values or more; got \[600.0\]"):
        studies.plan_study("pm", {"kind": "pressure_map", "geometry": "cylinder", "model": "general",
                                  "sweep": {"ri": {"start": 0.03, "stop": 0.09, "num": 5}, "T": [600.0]}})


def test_a_figure_that_cannot_be_drawn_is_named_with_what_to_do(tmp_path):
    from lasmp.pipeline import draw_figures

    study = studies.plan_study("tr", CASES["one_sigma0"])
    path = studies.compute(study, tmp_path)
    spec = {"plot": "lasmp.plots:temporary_radius_curve", "sel": {"geometry": "cylinder"}, "x": "no_such_dim",
            "paths": [str(tmp_path / "tr_cylinder.png")]}
    with pytest.raises(RuntimeError, match=r"figure 'tr_cylinder' \(lasmp.plots:temporary_radius_curve\) could not be "
                                           r"drawn from .*tr.h5: .*store and job files are kept: after a fix a "
                                           r"rerun only draws again"):
        draw_figures(path, [spec])


def test_a_damaged_store_is_named_by_the_figure_stage(tmp_path):
    """A chunk of the store that fails its checksum when a figure reads it (lazily, through dask: HDF5's OSError
    names no file) is named as the damaged store, not as a figure that could not be drawn."""
    import h5py

    from lasmp import store
    from lasmp.pipeline import draw_figures

    study = studies.plan_study("tr", CASES["one_sigma0"])
    path = studies.compute(study, tmp_path)
    with h5py.File(path, "r") as f:
        info = f["ri_temp"].id.get_chunk_info(0)
    data = bytearray(path.read_bytes())
    data[info.byte_offset + info.size // 2] ^= 0xFF
    path.write_bytes(bytes(data))
    specs = [{**spec, "paths": [str(tmp_path / f"{stem}.png")]} for stem, spec in studies.figure_specs(
        {"tr": study}).items()]
    # read lazily (h5netcdf, dask) the chunk fails with HDF5's OSError; whole, with netCDF-C's RuntimeError
    for in_memory, error in ((False, "OSError"), (True, "RuntimeError: NetCDF: HDF error")):
        with pytest.raises(store.CorruptFiles, match=rf"cannot be read: {path}: {error}.*The file is damaged"):
            draw_figures(path, specs, in_memory=in_memory)
    assert not list(tmp_path.glob("*.png"))
