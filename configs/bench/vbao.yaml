# Visibility-bitmask AO's cost against accuracy: slices x steps x thickness on forge/front and
# creature/three_quarter at R 1 m, against the full reference, with gtao's default beside it, and
# both with the G-buffer's second depth layer (configs/*-depth2.yaml).
# 320x180 keeps the references to minutes on two shared cores.
# `aolab bench configs/bench/vbao.yaml`; see docs/techniques/vbao.md.
name: vbao
frames: 3
warmup: 1
reference: {rays: 256}
techniques:
  vbao: ../vbao.yaml
  gtao: ../gtao.yaml
  vbao-depth2: ../vbao-depth2.yaml
  gtao-depth2: ../gtao-depth2.yaml
series:
  - name: slices-steps-thickness
    techniques: [vbao]
    scenes: {forge: [front], creature: [three_quarter]}
    sizes: [320x180]
    set: {ao.radius: 1}
    grid: {ao.slices: [1, 2, 4], ao.steps: [2, 4, 8], ao.thickness: [0.1, 0.25, 0.5, 1, 10]}
  - name: gtao-default
    techniques: [gtao]
    scenes: {forge: [front], creature: [three_quarter]}
    sizes: [320x180]
    set: {ao.radius: 1}
  - name: second-layer
    techniques: [vbao-depth2]
    scenes: {forge: [front], creature: [three_quarter]}
    sizes: [320x180]
    set: {ao.radius: 1}
    grid: {ao.slices: [1, 2], ao.steps: [4, 8], ao.thickness: [0.1, 0.25, 1]}
  - name: gtao-second-layer
    techniques: [gtao-depth2]
    scenes: {forge: [front], creature: [three_quarter]}
    sizes: [320x180]
    set: {ao.radius: 1}
    grid: {ao.steps: [4, 8]}
