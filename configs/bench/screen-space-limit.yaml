# The error split of docs/results.md: every technique at radii 0.5, 1 and 2 m on forge/front,
# against the full reference and against the screen-space limit (what a perfect screen-space
# method would output, docs/ground-truth.md). 320x180 keeps the limits' tracing to minutes on two shared cores.
# `aolab bench configs/bench/screen-space-limit.yaml`; see docs/benchmarks.md.
name: screen-space-limit
frames: 2
warmup: 1
reference: {rays: 256, limit: true}
techniques:
  alchemy: ../alchemy.yaml
  sao: ../sao.yaml
  ue4: ../ue4.yaml
  mssao: ../mssao.yaml
  gtao: ../gtao.yaml
  hbao: ../hbao.yaml
  ssao: ../ssao.yaml
series:
  - name: same-radius
    techniques: [alchemy, sao, ue4, gtao, hbao, ssao]
    scenes: {forge: [front]}
    sizes: [320x180]
    grid: {ao.radius: [0.5, 1, 2]}
  - name: same-radius-mssao
    techniques: [mssao]
    scenes: {forge: [front]}
    sizes: [320x180]
    grid: {ao.base.radius: [0.5, 1, 2]}
