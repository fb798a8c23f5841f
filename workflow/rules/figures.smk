# Figures, drawn only from the combined stores: one job per study draws all of its
# figures (importing matplotlib once), each as PNG and SVG in results/figures/ (an origami
# cycle's also as an animated GIF beside them), and writes the study's exports
# (each origami cycle as a FOLD file in results/<study>/fold/).

for _study in RUN.studies:
    if RUN.figures_of(_study):
        _params = figure_params(_study)

        rule:
            name:
                f"figures_{_study}"
            input:
                RUN.studies[_study].path,
            output:
                figure_outputs(_study),
            params:
                figures=_params["figures"],
                exports=_params["exports"],
            threads: 1
            log:
                f"logs/figures/{_study}.log",
            conda:
                "../envs/lasmp.yaml"
            script:
                "../scripts/figures.py"
