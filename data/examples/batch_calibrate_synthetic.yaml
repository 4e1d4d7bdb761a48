# A batch of `motid calibrate` trials on the bundled synthesised session (docs/batch.md): the
# calibration's sensitivity to the number of frames, the scale prior and the marker-offset bound.
#   motid batch data/examples/batch_calibrate_synthetic.yaml --workers 2 --out out/batch_calibrate
# batch.png shows the marker RMS per trial. Needs motid.calibrate in the Python package.
out: ../../out/batch_calibrate
defaults:
  subcommand: calibrate
  template: batch_calibrate_template.yaml
  substitutions: {static_frames: 5, motion_frames: 15, scale_sigma: 0.2, offset_bound: 0.03}
trials:
  - {name: nominal}
  - {name: motion_5, substitutions: {motion_frames: 5}}
  - {name: motion_30, substitutions: {motion_frames: 30}}
  - {name: static_1, substitutions: {static_frames: 1}}
  - {name: sigma_0.05, substitutions: {scale_sigma: 0.05}}
  - {name: sigma_1, substitutions: {scale_sigma: 1.0}}
  - {name: offsets_0.01, substitutions: {offset_bound: 0.01}}
  - {name: offsets_0.05, substitutions: {offset_bound: 0.05}}
