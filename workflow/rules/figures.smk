# Figures, drawn only from the combined stores: one job per study draws all of its
# figures (importing matplotlib once), each as PNG and SVG in results/figures/.

for _study, _stems in FIGURES_BY_STUDY.items():

    rule:
        name:
            f"figures_{_study}"
        input:
            STUDIES[_study].path,
        output:
            [f"results/figures/{stem}.{ext}" for stem in _stems for ext in ("png", "svg")],
        params:
            specs=[FIGURES[stem] for stem in _stems],
        threads: 1
        log:
            f"logs/figures/{_study}.log",
        conda:
            "../envs/lasmp.yaml"
        script:
            "../scripts/figures.py"
