# GTAO with the G-buffer's second depth layer (docs/techniques/gtao.md#the-second-depth-layer): the
# G-buffer peels the nearest surface more than min_separation behind the first, and GTAO takes the
# space between a first-layer surface (layer_thickness deep) and that second one as open, and the
# second layer's surfaces within the radius as occluders. min_separation is the one measured best on
# forge/front at R 1 m. The rest as in gtao.yaml.
# Tuned by `aolab tune` at R 1 m over the tuning set, at its shipped cost (1 slice of 4 steps), at 320x180
# (docs/tuning.md#which-views): mean final RMSE 0.076 there, 0.079 on the validation set (every view in
# docs/results.md). configs/bench/study/ keeps the study's Table 3.
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer, params: {min_separation: 0.3}}
  - name: ao
    plugin: gtao
    params: {radius: 0.9807, slices: 1, steps: 4, layer_thickness: 0.9707, falloff: 0, thickness: 0.001122, intensity: 1.334}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal, depth2: gbuffer.depth2}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
