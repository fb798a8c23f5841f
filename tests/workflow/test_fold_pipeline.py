"""A crease pattern of one's own through the pipeline, from sweep configs alone.

A Miura-ori sheet written by tools/miura_fold.py (the standard library only, not lasmp's
pattern code) and a hand-written two-fold strip (tests/data/fold) run through
`snakemake --cores 2` in a temporary directory: stores with the pattern dimension, figures
(PNG, SVG, and the cycle's animation as GIF), and each cycle exported as a FOLD file.
"""

import io
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import xarray as xr
import yaml
from PIL import Image, ImageChops, ImageStat

from lasmp.origami import fold, shape_memory_cycle

REPO = Path(__file__).resolve().parents[2]
MIURA = {
    "fold": "config/patterns/miura.fold", "name": "miura", "KB": 10.0,
    "materials": {"mu": 2.5e8, "KF": 1.0, "Kstar": 1.0},
    "supports": [{"nodes": {"z": "min"}, "fix": "z"}, {"nodes": {"nearest": [0, 0, 0]}, "fix": "xy"},
                 {"nodes": {"x": "max", "z": "min", "nearest": [1, 0, 0]}, "fix": "y"}],
    "loads": [{"nodes": {"x": "min"}, "force": [1.0, 0, 0]}, {"nodes": {"x": "max"}, "force": [-1.0, 0, 0]}],
    "response": {"relative_height": {"top": {"z": "max"}, "bottom": {"z": "min"}}},
    "light": {"edges": {"assignment": "M"}},
    "options": {"initial_step": 0.25},
}
STRIP = {
    "fold": "config/patterns/strip.fold", "materials": {"mu": 2.5e8, "KF": 1.0, "Kstar": 1.0},
    "supports": [{"nodes": {"x": 0.0}, "fix": "xyz"}, {"nodes": {"nearest": [0.01, 0.0, 0.0]}, "fix": "z"}],
    "loads": [{"nodes": {"x": "max"}, "force": [0.0, 0.0, 0.1]}], "options": {"initial_step": 0.3},
}
SWEEPS = {
    "miura": {"kind": "origami_cycle", "description": "a Miura-ori from FOLD, mountains lit", "pattern": MIURA},
    "strip_K": {"kind": "origami_cycle", "patterns": [STRIP], "sweep": {"Kstar": [0.5, 2.0]}, "animate": "cycles"},
}


def snakemake(workdir, *args, check=True):
    cmd = [sys.executable, "-m", "snakemake", "--snakefile", str(REPO / "Snakefile"), "--directory", str(workdir),
           *args]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    if check and proc.returncode != 0:
        raise AssertionError(f"snakemake {' '.join(args)} failed:\n{proc.stdout[-4000:]}\n{proc.stderr[-4000:]}")
    return proc


def write_config(workdir, sweeps):
    (workdir / "config" / "sweeps").mkdir(parents=True, exist_ok=True)
    (workdir / "config" / "config.yaml").write_text(yaml.safe_dump({"threads": 1, "studies": {}}))
    for name, study in sweeps.items():
        (workdir / "config" / "sweeps" / f"{name}.yaml").write_text(yaml.safe_dump(study, sort_keys=False))


def open_h5(path):
    with xr.open_dataset(path, engine="h5netcdf") as ds:
        return ds.load()


@pytest.fixture(scope="module")
def workdir(tmp_path_factory):
    work = tmp_path_factory.mktemp("fold_pipeline")
    (work / "config" / "patterns").mkdir(parents=True)
    subprocess.run([sys.executable, str(REPO / "tools" / "miura_fold.py"), str(work / "config/patterns/miura.fold"),
                    "--cells", "1", "1"], check=True, timeout=60)
    shutil.copy(REPO / "tests" / "data" / "fold" / "two_folds_strip.fold", work / "config" / "patterns" / "strip.fold")
    write_config(work, SWEEPS)
    snakemake(work, "--cores", "2")
    return work


def test_the_stores_have_the_pattern_dimension_and_match_the_cycle_run_directly(workdir):
    ds = open_h5(workdir / "results" / "miura.h5")
    assert ds["pattern"].values.tolist() == ["miura"]
    one = ds.sel(pattern="miura")
    assert int(one["status"]) == 0
    setup = fold.from_config(MIURA, base_dir=workdir)
    mask = fold.config.light_mask(setup)
    assert mask == {"folds": setup.light_folds.tolist()} and 0 < len(setup.light_folds) < setup.problem.structure.n_folds
    direct = shape_memory_cycle(setup.problem, stages=[{"load_factor": 1.0, "mask": mask}])
    n = direct.history.sizes["step"]
    np.testing.assert_allclose(one["nodes_temporary"].values, direct.nodes_temporary, rtol=1e-10, atol=1e-15)
    np.testing.assert_allclose(one["load_factor"].values[:n], direct.history["load_factor"].values)
    swept = open_h5(workdir / "results" / "strip_K.h5")
    assert swept["pattern"].values.tolist() == ["strip"] and swept["Kstar"].values.tolist() == [0.5, 2.0]
    assert swept["status"].values.ravel().tolist() == [0, 0]
    assert swept["fold_Kstar"].sel(pattern="strip").values.tolist() == [[0.5, 0.5], [2.0, 2.0]]


def test_figures_animation_and_fold_exports_are_written(workdir):
    results = workdir / "results"
    # the unswept cycle's figure has its GIF beside its PNG and SVG
    assert sorted(p.name for p in (results / "figures").iterdir()) == ["miura.gif", "miura.png", "miura.svg",
                                                                       "strip_K", "strip_K.png", "strip_K.svg"]
    # animate: cycles gives the swept study a GIF per cycle, each frame set from its own cycle
    gifs = sorted((results / "figures" / "strip_K").iterdir())
    assert [p.name for p in gifs] == ["strip-0.5.gif", "strip-2.gif"]
    frames = [Image.open(p).n_frames for p in gifs]
    assert all(n >= 10 for n in frames)
    last = []
    for p in gifs:  # the temporary shapes differ with K*
        image = Image.open(p)
        image.seek(image.n_frames - 1)
        last.append(image.convert("RGB"))
    assert ImageChops.difference(*last).getbbox() is not None
    assert sorted(p.name for p in (results / "miura" / "fold").iterdir()) == ["miura-default.fold"]
    assert sorted(p.name for p in (results / "strip_K" / "fold").iterdir()) == ["strip-0.5.fold", "strip-2.fold"]
    assert not list(results.rglob("*.tmp"))
    # the export: one frame per step of the stored cycle, the last the temporary shape
    ds = open_h5(results / "miura.h5").sel(pattern="miura")
    steps = int(np.isfinite(ds["load_factor"].values).sum())
    path = results / "miura" / "fold" / "miura-default.fold"
    data = json.loads(path.read_text())
    assert len(data["file_frames"]) == steps and "animation" in data["file_classes"]
    assert [f["frame_lasmp:phase"] for f in data["file_frames"]][:: steps - 1] == ["loading", "unloading"]
    last = fold.read(path, frame=steps, fold_angles="ignore")  # (the key frame is 0, the steps 1 … steps)
    n = last.n_nodes
    np.testing.assert_allclose(last.nodes, ds["nodes_temporary"].values[:n], rtol=1e-12, atol=1e-15)
    again = fold.read(path).problem()  # the file rebuilds its problem (lasmp's fields)
    assert again.name == "miura" and len(again.loads) == 2


def test_the_gif_animates_the_cycle_with_phase_and_load_factor(workdir):
    from lasmp import open_study
    from lasmp.plots.origami import CycleAnimation, animation_steps

    gif = workdir / "results" / "figures" / "miura.gif"
    ds = open_study(workdir / "results" / "miura.h5").sel(pattern="miura").load()
    phase = ds["phase"].values[np.isfinite(ds["load_factor"].values)]
    shown = animation_steps(phase)
    image = Image.open(gif)
    assert image.n_frames == len(shown) and 10 <= image.n_frames <= 80
    assert gif.stat().st_size < 2e6
    frames = []
    for k in (0, len(shown) // 2, len(shown) - 1):
        image.seek(k)
        frames.append(image.convert("RGB"))
    assert ImageChops.difference(frames[0], frames[1]).getbbox() is not None  # the shape moves

    redraw = CycleAnimation(ds)
    labels = [redraw.label(int(s)) for s in shown]
    assert labels[0].startswith("miura, K* = 1 N: loading") and "ε = 0.000" in labels[0]
    assert any("irradiation" in t for t in labels) and "unloading (irradiated)" in labels[-1]
    assert all(f"ε = {ds['load_factor'].values[s]:.3f}" in t for s, t in zip(shown, labels))
    # the GIF's middle frame is the store's redraw of that frame, title and all
    k = len(shown) // 2
    assert redraw.draw(k) == labels[k] and redraw.fig.texts[0].get_text() == labels[k]
    buffer = io.BytesIO()
    redraw.fig.savefig(buffer, format="rgba", dpi=redraw.dpi)  # as the Pillow writer grabs a frame
    drawn = Image.frombuffer("RGBA", frames[1].size, buffer.getbuffer()).convert("RGB")
    same = sum(ImageStat.Stat(ImageChops.difference(drawn, frames[1])).mean)
    other = sum(ImageStat.Stat(ImageChops.difference(drawn, frames[0])).mean)
    assert same < 0.5 * other


def test_editing_the_fold_file_reruns_only_its_cycles(workdir):
    assert "Nothing to be done" in snakemake(workdir, "-n").stdout
    path = workdir / "config" / "patterns" / "strip.fold"
    saved = path.read_text()
    try:
        path.write_text(saved.replace("three panels in a row", "three panels in a row, edited"))
        dry = snakemake(workdir, "-n").stdout
        assert re.search(r"^solve\s+1$", dry, re.M)  # the strip's two cycles (one job: one pattern's cycles)
        assert "output: results/strip_K.h5" in dry and "output: results/miura" not in dry
    finally:
        path.write_text(saved)
    assert "Nothing to be done" in snakemake(workdir, "-n").stdout


def test_a_bad_pattern_entry_stops_the_workflow_before_any_job(tmp_path):
    (tmp_path / "config" / "patterns").mkdir(parents=True)
    shutil.copy(REPO / "tests" / "data" / "fold" / "two_folds_strip.fold", tmp_path / "config" / "patterns" / "strip.fold")
    bad = {**STRIP, "loads": [{"nodes": {"x": 0.5}, "force": [0, 0, 1]}]}
    write_config(tmp_path, {"bad": {"kind": "origami_cycle", "pattern": bad}})
    proc = snakemake(tmp_path, "--cores", "1", check=False)
    assert proc.returncode != 0
    assert "config/sweeps/bad.yaml: study 'bad': pattern.loads[0].nodes: node selector {'x': 0.5} selects nothing" in (
        proc.stdout + proc.stderr)
    assert not (tmp_path / "results").exists()
