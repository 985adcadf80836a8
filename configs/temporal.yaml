# Temporal accumulation over GTAO at 1 slice per frame on the default contact scene: render with
# --warmup 0 --frames N to see N frames accumulated; the rest as in gtao.yaml.
# Tuned by `aolab tune` at R 1 m over the tuning set, at its shipped cost (1 slice per frame), at 320x180
# (docs/tuning.md#which-views): mean final RMSE 0.077 there, 0.077 on the validation set (every view in
# docs/results.md). configs/bench/study/ keeps the study's Table 3.
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - name: ao
    plugin: gtao
    params: {radius: 0.9807, slices: 1, steps: 4, falloff: 0, thickness: 0.001122, intensity: 1.334}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}
  - name: temporal
    plugin: temporal
    params: {alpha: 0.1}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: temporal.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
