# Which technique for a budget at 1920x1080: every technique against one reference (R 1 m), on one
# view, at a few costs each around the settings `aolab tune` found at 320x180 (docs/results.md), so
# that the report's per-budget table and `aolab recommend --budget-ms B` answer at 1080p in minutes
# where the study sweep takes far longer. `aolab bench configs/bench/budget-1080p.yaml`.
name: budget-1080p
frames: 10
warmup: 3
reference: {rays: 256, radius: 1}
techniques:
  alchemy: ../alchemy.yaml   # tuned at R 1 m: r 0.757, 14 samples
  sao: ../sao.yaml           # tuned at R 1 m, 8 samples
  ue4: ../ue4.yaml           # tuned at R 1 m, 8 samples x 4 steps
  mssao: ../mssao.yaml       # tuned at R 1 m, over Alchemy with 16 samples
  gtao: {config: ../gtao.yaml, set: {ao.radius: 1.07, ao.thickness: 0.022, ao.intensity: 1.35}}  # the 320x180 tune's best
  hbao: {config: ../hbao.yaml, set: {ao.radius: 1}}
  ssao: {config: ../ssao.yaml, set: {ao.radius: 1}}
  temporal: {config: ../temporal.yaml, set: {ao.radius: 1}}  # GTAO 1 slice x 4 steps, accumulated over the 13 frames
series:
  - name: alchemy
    techniques: [alchemy]
    scenes: {forge: [front]}
    sizes: [1920x1080]
    grid: {ao.samples: [2, 4, 8, 14]}
  - name: sao-ue4
    techniques: [sao, ue4]
    scenes: {forge: [front]}
    sizes: [1920x1080]
    grid: {ao.samples: [2, 4, 8]}
  - name: mssao
    techniques: [mssao]
    scenes: {forge: [front]}
    sizes: [1920x1080]
    grid: {ao.base.samples: [4, 8, 16]}
  - name: gtao
    techniques: [gtao]
    scenes: {forge: [front]}
    sizes: [1920x1080]
    grid: {ao.slices: [1, 3], ao.steps: [2, 5]}
  - name: hbao
    techniques: [hbao]
    scenes: {forge: [front]}
    sizes: [1920x1080]
    grid: {ao.directions: [2, 4]}
  - name: ssao
    techniques: [ssao]
    scenes: {forge: [front]}
    sizes: [1920x1080]
    grid: {ao.samples: [4, 8, 16]}
  - name: temporal
    techniques: [temporal]
    scenes: {forge: [front]}
    sizes: [1920x1080]
