# What half and quarter resolution cost and lose: GTAO and Alchemy (the shipped configs at R 1 m)
# on forge/front at full resolution, with the AO pass alone scaled (the blur after the upsample) and
# with the AO pass and the blur both scaled (the blur before the upsample, its radius scaled too so
# that it spans the same pixels of the frame: 2 at 0.5, 1 at 0.25); docs/results.md. 320x180
# keeps the references to seconds; the 1920x1080 and 3840x2160 series time the same at the targets'
# sizes. `aolab bench configs/bench/scale.yaml`.
name: scale
frames: 5
warmup: 2
reference: {rays: 256, radius: 1}
techniques:
  gtao: {config: ../gtao.yaml, set: {ao.radius: 1}}
  alchemy: ../alchemy.yaml
series:
  - name: full
    scenes: {forge: [front]}
    sizes: [320x180, 1920x1080, 3840x2160]
  - name: ao-scaled
    scenes: {forge: [front]}
    sizes: [320x180, 1920x1080, 3840x2160]
    grid: {ao.scale: [0.5, 0.25]}
  - name: ao-and-blur-half
    scenes: {forge: [front]}
    sizes: [320x180, 1920x1080, 3840x2160]
    set: {ao.scale: 0.5, blur.scale: 0.5, blur.radius: 2}
  - name: ao-and-blur-quarter
    scenes: {forge: [front]}
    sizes: [320x180, 1920x1080, 3840x2160]
    set: {ao.scale: 0.25, blur.scale: 0.25, blur.radius: 1}
