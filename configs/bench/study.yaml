# The study's measurements (its Tables 3-26, beside ours in docs/results.md) on aolab's scenes, with
# the accuracy against ray-traced AO that the study did not have. MSSAO's per-level times
# (Table 24) are in every MSSAO row. `aolab bench configs/bench/study.yaml`; see docs/benchmarks.md.
name: study
frames: 10
warmup: 3
reference: {rays: 256}
techniques:
  alchemy: study/alchemy.yaml  # Table 3 defaults (configs/*.yaml ship tuned ones): r 1 m, 16 samples
  sao: study/sao.yaml          # r 10 m, 8 samples
  ue4: study/ue4.yaml          # r 0.05 m, 8 samples
  mssao: study/mssao.yaml      # over Alchemy, r 2 m, 16 samples, 5 levels
  gtao: ../gtao.yaml        # not in the study: ground-truth AO, 1 slice x 4 steps
  hbao: ../hbao.yaml        # not in the study: 4 directions x 4 steps
  ssao: ../ssao.yaml        # not in the study: the classic hemisphere kernel, 16 samples
  temporal: ../temporal.yaml  # not in the study: GTAO 1 slice x 4 steps per frame, accumulated over 13 frames
series:
  - name: defaults  # Tables 4-11: the Table 3 defaults, three scenes x two views
    techniques: [alchemy, sao, ue4, mssao]
    scenes: {forge: [front, anvil], creature: [three_quarter, back], village: [street, aerial]}
    sizes: [1920x1080]
  - name: alchemy-grid  # Table 15
    techniques: [alchemy]
    scenes: {forge: [front]}
    sizes: [1920x1080]
    grid: {ao.samples: [8, 16, 32], ao.radius: [0.5, 1, 1.5, 2]}
  - name: sao-grid  # Table 18
    techniques: [sao]
    scenes: {forge: [front]}
    sizes: [1920x1080]
    grid: {ao.samples: [4, 8, 16], ao.radius: [2.5, 5, 10, 20]}
  - name: ue4-grid  # Table 22
    techniques: [ue4]
    scenes: {forge: [front]}
    sizes: [1920x1080]
    grid: {ao.samples: [4, 8, 16], ao.radius: [0.05, 0.25, 0.5, 1]}
  - name: mssao-grid  # Table 23: the base technique's samples and radius
    techniques: [mssao]
    scenes: {forge: [front]}
    sizes: [1920x1080]
    grid: {ao.base.samples: [8, 16, 32], ao.base.radius: [0.5, 1, 1.5, 2]}
  - name: alchemy-vs-sao  # Table 21; the plugins stop at 64 samples where the study went to 100
    techniques: [alchemy, sao]
    scenes: {forge: [front]}
    sizes: [1920x1080]
    grid: {ao.samples: [16, 64], ao.radius: [0.5, 1, 10]}
  - name: resolutions  # Table 26: AO at 720p, 1080p and 4K
    techniques: [alchemy, sao, ue4, mssao]
    scenes: {forge: [front]}
    sizes: [1280x720, 1920x1080, 3840x2160]
  - name: same-radius  # every technique against one reference: Table 3's radii differ 200x
    techniques: [alchemy, sao, ue4, gtao, hbao, ssao, temporal]
    scenes: {forge: [front]}
    sizes: [1920x1080]
    grid: {ao.radius: [0.5, 1, 2]}
  - name: same-radius-mssao
    techniques: [mssao]
    scenes: {forge: [front]}
    sizes: [1920x1080]
    grid: {ao.base.radius: [0.5, 1, 2]}
