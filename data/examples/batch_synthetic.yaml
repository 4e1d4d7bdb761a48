# A batch of `motid optimize` trials on built-in models (no data files needed), made from one
# template with per-trial substitutions (docs/batch.md):
#   motid batch data/examples/batch_synthetic.yaml --workers 2 --out out/batch_synthetic
# writes out/batch_synthetic/batch.csv, batch.json, batch.png and a folder per trial.
out: ../../out/batch_synthetic     # relative to this file; --out overrides
retries: 2                         # Dask's retries of a trial whose worker died or raised
defaults:
  subcommand: optimize
  template: batch_reach.yaml       # relative to this file
  substitutions: {model: serial3, grid_step: 0.01, tau_limit: 5.0}
trials:
  - {name: reach_a, substitutions: {q1: 0.5, q2: 0.6}}
  - {name: reach_b, substitutions: {q1: -0.5, q2: 0.6}}
  - {name: reach_c, substitutions: {q1: 0.8, q2: -0.3}}
  - {name: reach_d, substitutions: {q1: 0.2, q2: 0.9}}
  - {name: reach_e, substitutions: {q1: -0.7, q2: -0.7}}
  - {name: reach_f, substitutions: {q1: 1.0, q2: 0.0}}
  - {name: reach_serial5, substitutions: {model: serial5, q1: 0.4, q2: 0.4}}
  - {name: reach_fine_grid, substitutions: {q1: 0.5, q2: 0.6, grid_step: 0.005}}
