# Stability beside speed: every technique's jitter and orbit flicker (docs/stability.md) with its
# pass times, on forge/front at 320x180, the size of `aolab stability`'s tables, so that the
# references traced for every frame there are reused here. The study's sweep (study.yaml) with
# `stability:` would trace those references at 1920x1080 for every view and radius: hours on a
# software renderer. `aolab bench configs/bench/stability.yaml`; see docs/stability.md.
name: stability
frames: 5
warmup: 2
reference: {rays: 256}
stability: [jitter, orbit]
techniques:
  alchemy: study/alchemy.yaml  # Table 3: r 1 m, 16 samples
  sao: study/sao.yaml          # r 10 m, 8 samples
  ue4: study/ue4.yaml          # r 0.05 m, 8 samples
  mssao: study/mssao.yaml      # over Alchemy, r 2 m
  gtao: ../gtao.yaml           # r 0.5 m, 1 slice x 4 steps
  hbao: ../hbao.yaml           # r 0.5 m, 4 directions x 4 steps
  ssao: ../ssao.yaml           # r 0.5 m, 16 samples
  temporal: ../temporal.yaml   # GTAO accumulated
series:
  - name: defaults  # Table 3's parameters
    scenes: {forge: [front]}
    sizes: [320x180]
  - name: samples  # what more taps buy in steadiness, and what they cost
    techniques: [alchemy, sao]
    scenes: {forge: [front]}
    sizes: [320x180]
    grid: {ao.samples: [4, 8, 16, 32]}
  - name: same-radius  # every technique against one reference
    techniques: [alchemy, sao, ue4, gtao, hbao, ssao, temporal]
    scenes: {forge: [front]}
    sizes: [320x180]
    set: {ao.radius: 1}
  - name: same-radius-mssao
    techniques: [mssao]
    scenes: {forge: [front]}
    sizes: [320x180]
    set: {ao.base.radius: 1}
