# Figures, drawn only from the combined stores: one job per study draws all of its
# figures (importing matplotlib once), each as PNG and SVG in results/figures/.

for _study in RUN.studies:
    if RUN.figures_of(_study):

        rule:
            name:
                f"figures_{_study}"
            input:
                RUN.studies[_study].path,
            output:
                figure_outputs(_study),
            params:
                specs=[RUN.figures[stem] for stem in RUN.figures_of(_study)],
            threads: 1
            log:
                f"logs/figures/{_study}.log",
            conda:
                "../envs/lasmp.yaml"
            script:
                "../scripts/figures.py"
