# Visibility-bitmask AO with the G-buffer's second depth layer (docs/techniques/vbao.md#the-second-depth-layer):
# the G-buffer peels the nearest surface more than min_separation behind the first, and each vbao tap
# whose pixel has one covers two intervals, the first surface's and the second's, each `thickness`
# deep by the same rule (along its normal, hence normal2), the space between them open; min_separation
# is gtao-depth2.yaml's. The most accurate setting measured on forge/front, at many times the cost, is
# slices 2, steps 12, rounding touched, thickness 0.1 (docs/techniques/vbao.md#the-second-depth-layer).
# The rest as in vbao.yaml.
# Tuned by `aolab tune` at R 1 m over the tuning set, at its shipped cost (1 slice of 4 steps), at 320x180
# (docs/tuning.md#which-views): mean final RMSE 0.074 there, 0.076 on the validation set (every view in
# docs/results.md). configs/bench/study/ keeps the study's Table 3.
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer, params: {min_separation: 0.3}}
  - name: ao
    plugin: vbao
    params: {radius: 0.9805, slices: 1, steps: 4, thickness: 0.2715, thickness_along: normal, weighting: cosine, rounding: half, intensity: 1.342}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal, depth2: gbuffer.depth2, normal2: gbuffer.normal2}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
