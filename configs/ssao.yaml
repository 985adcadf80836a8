# Classic hemisphere-kernel SSAO on the default contact scene; the rest as in ue4.yaml.
# Tuned by `aolab tune` at R 1 m at its shipped cost (16 samples), at 320x180, on the default scene
# alone: the tune over the tuning set (radius 1.806 m, intensity 1.2) reaches 0.042 there, above the
# 0.040 every config keeps, and is no better on the validation set (docs/results-notebook.md). Mean
# final RMSE over the tuning set (docs/tuning.md#which-views) 0.102, over the validation set 0.094
# (every view in docs/results.md). configs/bench/study/ keeps the study's Table 3.
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - name: ao
    plugin: ssao
    params: {radius: 1.317, samples: 16, bias: 0, intensity: 1.535}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
