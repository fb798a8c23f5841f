# The run's summary: per study, its points, how many solves converged, which failed with which
# status, and where its store and figures are (lasmp.summary). Written as results/summary.json
# and, for the Snakemake report, as a table; printed when a run ends (also after a failure).


# A script, not a `run:` block: Snakemake spawns a `run:` job as a new Snakemake process that
# parses the whole workflow again (about 2.4 s of waiting, measured, against about 1 s here).
rule summary:
    localrule: True  # a second of reading: not worth a cluster job
    input:
        [RUN.studies[name].path for name in RUN.default_studies()],
    output:
        json="results/summary.json",
        tsv=report("results/summary.tsv", caption="../report/summary.rst", category="summary"),
    params:
        studies=RUN.default_studies(),
    threads: 1
    log:
        "logs/summary.log",
    conda:
        "../envs/lasmp.yaml"
    script:
        "../scripts/summary.py"


onsuccess:
    print_summary()


onerror:
    print_summary()
