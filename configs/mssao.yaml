# Multi-scale AO over Alchemy on the default contact scene; the rest as in alchemy.yaml.
# The AO pass carries the values `aolab tune` fitted to the ray-traced reference at R 1 m on forge/front
# (docs/tuning.md; before and after in docs/results.md); configs/bench/study/ keeps the study's Table 3.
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
      weights: [0.6073, 1.706, 0.0291, 1.401, 3.306]
      merge_threshold: 0.08198
      depth_tolerance: 0.02471
    base:
      plugin: alchemy
      params: {radius: 1.61, samples: 16, sigma: 0.1327, beta: 0.08828, k: 2.474, epsilon: 0.296}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
