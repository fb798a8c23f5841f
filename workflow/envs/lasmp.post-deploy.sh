#!/usr/bin/env bash
# Install lasmp from the checkout into the rule environment (run by Snakemake, with the
# environment activated, from the directory snakemake runs in: the repository root,
# unless LASMP_SOURCE says where the checkout is).
set -euo pipefail
python -m pip install --no-deps "${LASMP_SOURCE:-.}"
