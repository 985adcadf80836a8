# Visibility-bitmask AO on the default contact scene; the rest as in gtao.yaml: 1 slice of 4 steps,
# interleaved 4x4 and blurred (docs/techniques/vbao.md).
# Tuned by `aolab tune` at R 1 m over the tuning set, at its shipped cost (1 slice of 4 steps), at 320x180
# (docs/tuning.md#which-views): mean final RMSE 0.079 there, 0.077 on the validation set (every view in
# docs/results.md). configs/bench/study/ keeps the study's Table 3.
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - name: ao
    plugin: vbao
    params: {radius: 1.024, slices: 1, steps: 4, thickness: 0.513, thickness_along: normal, weighting: cosine, rounding: half, intensity: 1.305}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
