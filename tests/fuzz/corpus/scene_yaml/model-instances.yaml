instances:
  - {name: floor, shape: plane, size: [4, 4]}
  - {name: model, file: missing.glb, translate: [0, 1, 0], scale: 2}
  - {name: here, file: ., rotate_deg: [0, 90, 0]}
views:
  front: {eye: [0, 1, 5], target: [0, 0, 0], fov_y_deg: 50}
