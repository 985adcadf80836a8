techniques: {alchemy: alchemy.yaml}
series: [{name: s, scenes: {corner: [front]}, sizes: [16x9], grid: {ao.smaples.x: [4]}}]
