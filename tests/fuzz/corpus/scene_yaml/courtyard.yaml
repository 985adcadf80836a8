# A small courtyard built from every primitive shape: walls, a colonnade under a gable roof, a
# fountain (basin, rim, ball) and a stack of crates. Load it with --scene assets/scenes/courtyard.yaml.
instances:
  - {name: floor, shape: plane, size: [20, 20], colour: [0.72, 0.7, 0.66]}
  - {name: back_wall, shape: box, size: [12, 3, 0.4], translate: [0, 1.5, -6.2], colour: [0.8, 0.76, 0.7]}
  - {name: left_wall, shape: box, size: [0.4, 3, 12], translate: [-6.2, 1.5, 0], colour: [0.8, 0.76, 0.7]}
  - {name: column_1, shape: cylinder, radius: 0.2, height: 2.6, translate: [-3, 1.3, -4.5]}
  - {name: column_2, shape: cylinder, radius: 0.2, height: 2.6, translate: [-1, 1.3, -4.5]}
  - {name: column_3, shape: cylinder, radius: 0.2, height: 2.6, translate: [1, 1.3, -4.5]}
  - {name: column_4, shape: cylinder, radius: 0.2, height: 2.6, translate: [3, 1.3, -4.5]}
  - {name: roof, shape: prism, size: [8, 0.8, 2], translate: [0, 3, -5], colour: [0.55, 0.3, 0.22]}
  - {name: basin, shape: cylinder, radius: 1.2, height: 0.5, segments: 48, translate: [0, 0.25, 0]}
  - {name: rim, shape: torus, radius: 1.2, tube_radius: 0.1, translate: [0, 0.5, 0]}
  - {name: ball, shape: sphere, radius: 0.4, translate: [0, 0.9, 0], colour: [0.4, 0.5, 0.7]}
  - {name: crate_1, shape: box, size: [0.8, 0.8, 0.8], translate: [-4.5, 0.4, 3], rotate_deg: [0, 15, 0], colour: [0.6, 0.45, 0.3]}
  - {name: crate_2, shape: box, size: [0.8, 0.8, 0.8], translate: [-4.5, 1.2, 3], rotate_deg: [0, 40, 0], scale: 0.75, colour: [0.6, 0.45, 0.3]}
views:
  gate: {eye: [2, 1.7, 8], target: [0, 1, -2], fov_y_deg: 55}
  fountain: {eye: [2.5, 1.4, 2.5], target: [0, 0.5, 0], fov_y_deg: 50}
paths:
  orbit: {orbit: {center: [0, 1, 0], radius: 7, height: 2}, fov_y_deg: 55, frames: 120}
  walk:
    frames: 60
    keys:
      - {eye: [2, 1.7, 8], target: [0, 1, -2], fov_y_deg: 55}
      - {eye: [2.5, 1.4, 2.5], target: [0, 0.5, 0], fov_y_deg: 50}
