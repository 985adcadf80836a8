# Alchemy AO on the default contact scene, blurred depth-aware, multiplied into the lit scene.
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - name: ao
    plugin: alchemy
    params: {radius: 1.0, samples: 16}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
