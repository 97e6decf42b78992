# The software of every rule, for `snakemake --use-conda` (the README's `make` targets use the
# project's venv instead, with the same package and pins from pyproject.toml).
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  - pip:
      - -e ../..
