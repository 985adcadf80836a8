# A smoke test of `aolab bench` that CI runs in seconds: two techniques at two sample counts, and
# MSSAO at two sizes, so that every chart of the report has something to draw.
name: quick
frames: 2
warmup: 1
reference: {rays: 16}
techniques:
  alchemy: ../alchemy.yaml
  sao: ../sao.yaml
  mssao: ../mssao.yaml
series:
  - name: samples
    techniques: [alchemy, sao]
    scenes: {forge: [front]}
    sizes: [160x90]
    set: {ao.radius: 1}  # one reference for both, so their errors compare
    grid: {ao.samples: [4, 8]}
  - name: sizes
    techniques: [mssao]
    scenes: {forge: [front]}
    sizes: [160x90, 320x180]
    set: {ao.levels: 3}
