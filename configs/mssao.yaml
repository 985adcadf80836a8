# Multi-scale AO over Alchemy on the default contact scene; the rest as in alchemy.yaml.
# Tuned by `aolab tune` at R 1 m over the tuning set, at its shipped cost (5 levels, 16 base samples),
# at 320x180 (docs/tuning.md#which-views), from Alchemy's values with the coarse levels' weights at 0:
# mean final RMSE 0.085 there, 0.086 on the validation set (every view in docs/results.md). The
# tune keeps the coarse levels off: at R 1 m they only add error (docs/results-notebook.md).
# configs/bench/study/ keeps the study's Table 3.
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - name: ao
    plugin: mssao
    params:
      levels: 5
      combine: weighted
      weights: [0.6286, 0, 0, 0, 0]
      blur: true
      merge_threshold: 0.09831
      depth_tolerance: 0.0209
    base:
      plugin: alchemy
      params: {radius: 0.811, samples: 16, sigma: 1.45, beta: 0.0002535, k: 0.7966, epsilon: 0.03804}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
