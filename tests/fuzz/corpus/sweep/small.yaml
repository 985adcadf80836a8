name: small
frames: 1
warmup: 0
reference: {rays: 8}
techniques: {alchemy: alchemy.yaml, sao: sao.yaml, mssao: mssao.yaml}
series:
  - name: samples
    techniques: [alchemy, sao]
    scenes: {corner: [front, oblique]}
    sizes: [16x9]
    set: {ao.radius: 1}
    grid: {ao.samples: [4, 8], ao.radius: {from: 0.5, to: 1.5, step: 0.5}}
  - name: levels
    techniques: [mssao]
    scenes: {forge: [front]}
    sizes: [16x9, 32x18]
    set: {ao.levels: 3}
