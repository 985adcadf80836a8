# Foveated tap counts against accuracy (docs/foveation.md): the shipped alchemy and a gtao with
# steps to drop, at 1920x1080 on forge/front, with the centre on screen, the inner and outer angles
# of the done-when (10 and 30 deg) and the share kept beyond the outer one from 1 (no saving) down.
# `aolab bench configs/bench/foveation.yaml`; the report charts AO ms against the final RMSE.
name: foveation
frames: 10
warmup: 3
reference: {rays: 256, radius: 1}
techniques:
  alchemy: ../alchemy.yaml                                              # 14 samples
  gtao: {config: ../gtao.yaml, set: {ao.radius: 1, ao.steps: 8}}       # 1 slice x 8 steps
series:
  - name: min_fraction
    scenes: {forge: [front]}
    sizes: [1920x1080]
    set: {ao.foveation: {inner_deg: 10, outer_deg: 30}}
    grid: {ao.foveation.min_fraction: [1, 0.5, 0.25]}
