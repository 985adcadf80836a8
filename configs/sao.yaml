# Scalable AO on the default contact scene: the same pipeline as alchemy.yaml but for the AO pass.
# Tuned by `aolab tune` at R 1 m over the tuning set, at its shipped cost (8 samples), at 320x180
# (docs/tuning.md#which-views): mean final RMSE 0.094 there, 0.104 on the validation set (every view in
# docs/results.md). configs/bench/study/ keeps the study's Table 3.
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - name: ao
    plugin: sao
    params: {radius: 1.158, samples: 8, turns: 23, sigma: 3.675, beta: 0.1376, k: 1.916}
    inputs: {depth: gbuffer.depth}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
