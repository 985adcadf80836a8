# GTAO with the G-buffer's second depth layer (docs/techniques/gtao.md#the-second-depth-layer): the
# G-buffer peels the nearest surface more than min_separation behind the first, and GTAO takes the
# space between a first-layer surface (layer_thickness deep) and that second one as open, and the
# second layer's surfaces within the radius as occluders. Both values are the ones measured best on
# forge/front at R 1 m (docs/techniques/gtao.md#the-second-depth-layer). The rest as in gtao.yaml.
output: {width: 1280, height: 720}
scene: default
camera: {eye: [5.5, 3.2, 6.5], target: [0, 0.6, 0], fov_y_deg: 50, near: 0.1, far: 100}
passes:
  - {name: gbuffer, plugin: gbuffer, params: {min_separation: 0.3}}
  - name: ao
    plugin: gtao
    params: {radius: 0.5, slices: 1, steps: 4, layer_thickness: 1}
    inputs: {depth: gbuffer.depth, normal: gbuffer.normal, depth2: gbuffer.depth2}
  - name: blur
    plugin: blur
    params: {mode: bilateral, radius: 4}
    inputs: {ao: ao.ao, depth: gbuffer.depth}
  - name: blend
    plugin: blend
    inputs: {ao: blur.ao, color: gbuffer.color}
