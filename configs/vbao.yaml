# Visibility-bitmask AO on the default contact scene; the rest as in gtao.yaml. The AO pass keeps the
# plugin's defaults, chosen against the 1 m reference on forge/front and creature/three_quarter
# (docs/techniques/vbao.md): 1 slice of 4 steps, interleaved 4x4 and blurred, cosine-weighted
# sectors, half-covered rounding, 0.2 m thickness along each tap's normal. The radius is the scene's
# reach (0.5 m here).
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer}
  - name: ao
    plugin: vbao
    params: {radius: 0.5, slices: 1, steps: 4}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
