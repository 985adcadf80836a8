# Alchemy AO on the default contact scene, blurred depth-aware, multiplied into the lit scene.
# Tuned by `aolab tune` at R 1 m over the tuning set, at its shipped cost (14 samples), at 320x180
# (docs/tuning.md#which-views): mean final RMSE 0.089 there, 0.088 on the validation set (every view in
# docs/results.md). configs/bench/study/ keeps the study's Table 3.
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - name: ao
    plugin: alchemy
    params: {radius: 0.876, samples: 14, sigma: 0.7408, beta: 0.0002684, k: 0.8802, epsilon: 0.003838}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
