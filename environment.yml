# Conda route: `conda env create -f environment.yml && conda activate paper_lib && pip install -e . --no-deps`
# The pins are the same as pyproject.toml's (tests/test_environment.py checks it); they are
# installed from PyPI through pip so both routes get the very same wheels.
name: paper_lib
channels:
  - conda-forge
dependencies:
  - python=3.11
  - pip
  # paper_lib's fuzzy k-means kernel is C (paper_lib/method/_fuzzy.c), built by pip install
  - c-compiler
  - pip:
      - -c constraints.txt
      - numpy==2.4.6
      - scipy==1.17.1
      - scikit-learn==1.9.1
      - joblib==1.6.0
      - threadpoolctl==3.8.0
      - matplotlib==3.11.2
      - pyvista==0.49.3
      - vtk==9.7.2
      - pooch==1.9.0
      - tqdm==4.70.1
      - kneed==0.9.0
      - imageio==2.38.2
      - imageio-ffmpeg==0.8.1
      - jupyterlab==4.6.7
      - ipywidgets==8.1.9
      - ipykernel==7.4.0
      - nbval==0.11.0
      - pytest==9.2.0
      - pytest-xdist==3.9.0
      - hypothesis==6.155.2
      - bvh==0.3
      - playwright==1.65.2
      - sphinx==9.0.4
      - myst-nb==1.4.0
      - sphinx-argparse==0.6.1
      - numpydoc==1.11.0
      - furo==2025.12.19
      - trame-pyvista==0.3.6
      - hmmlearn==0.3.3
      - scikit-fuzzy==0.5.0
