# Unreal Engine 4-style AO on the default contact scene; the rest as in alchemy.yaml.
# The AO pass carries the values `aolab tune` fitted to the ray-traced reference at R 1 m on forge/front
# (docs/tuning.md; before and after in docs/results.md); configs/bench/study/ keeps the study's Table 3.
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - name: ao
    plugin: ue4
    params: {radius: 1.139, samples: 8, steps: 4, intensity: 1.636, power: 0.8748, bias: 0.178, jitter: false}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
