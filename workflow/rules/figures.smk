# Figures, drawn only from the combined stores.


rule figure:
    input:
        figure_store,
    output:
        png="results/figures/{figure}.png",
        svg="results/figures/{figure}.svg",
    params:
        spec=figure_spec,
    threads: 1
    log:
        "logs/figures/{figure}.log",
    conda:
        "../envs/lasmp.yaml"
    script:
        "../scripts/figure.py"
