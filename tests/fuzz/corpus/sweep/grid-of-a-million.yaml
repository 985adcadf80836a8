techniques: {alchemy: alchemy.yaml}
series: [{name: big, scenes: {corner: [front]}, sizes: [16x9],
  grid: {ao.radius: {from: 1, to: 1000, step: 1}, ao.samples: {from: 1, to: 1000, step: 1}}}]
