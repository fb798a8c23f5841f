# Software of every rule, for `snakemake --sdm conda` (e.g. on a cluster without the
# project's .venv). The pins are those of requirements.lock; lasmp itself is installed
# from the checkout by lasmp.post-deploy.sh. Local runs use the .venv and ignore this.
channels:
  - conda-forge
  - nodefaults
dependencies:
  - python=3.11
  - pip
  - pip:
      - numpy==2.4.6
      - scipy==1.17.1
      - h5py==3.16.0
      - h5netcdf==1.8.3
      - netCDF4==1.7.5.1.post1
      - xarray==2026.9.0
      - pandas==3.1.2
      - dask==2026.11.0
      - matplotlib==3.11.2
      - mpmath==1.4.1
      - PyYAML==6.0.4
      - jsonschema==4.26.0
