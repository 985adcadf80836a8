# Alchemy AO on the default contact scene, blurred depth-aware, multiplied into the lit scene.
# The AO pass carries the values `aolab tune` fitted to the ray-traced reference at R 1 m on forge/front,
# creature/three_quarter and village/street (docs/tuning.md; before and after in docs/results.md);
# configs/bench/study/ keeps the study's Table 3.
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - name: ao
    plugin: alchemy
    params: {radius: 0.7574, samples: 14, sigma: 0.7147, beta: 0.00235, k: 0.8633, epsilon: 0.0004267}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
