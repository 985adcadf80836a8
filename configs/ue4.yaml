# Unreal Engine 4-style AO on the default contact scene; the rest as in alchemy.yaml.
# Tuned by `aolab tune` at R 1 m over the tuning set, at its shipped cost (8 samples of 4 steps), at 320x180
# (docs/tuning.md#which-views): mean final RMSE 0.083 there, 0.082 on the validation set (every view in
# docs/results.md). configs/bench/study/ keeps the study's Table 3.
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - name: ao
    plugin: ue4
    params: {radius: 1.068, samples: 8, steps: 4, intensity: 1.78, power: 0.8715, bias: 0.1359, jitter: false}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
