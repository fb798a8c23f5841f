# The run's summary: per study, its points, how many solves converged, which failed with which
# status, and where its store and figures are (lasmp.summary). Written as results/summary.json
# and, for the Snakemake report, as a table; printed when a run ends (also after a failure).


# Run in Snakemake's own process (`run:`): the run is planned there already, and reading the
# stores' status variables takes about 0.1 s against a second to start a job.
rule summary:
    localrule: True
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
    run:
        write_summary(params.studies, output.json, output.tsv, log[0])


onsuccess:
    print_summary()


onerror:
    print_summary()
