# scenes/kitchen.yaml with every box as meshes/cube.stl scaled to its size (scripts/make_kitchen_mesh.py).
name: kitchen_mesh
robot:
  base:
    position: [-0.5, -0.3, 0.35]
    rotation: [[-1, 0, 0], [0, -1, 0], [0, 0, 1]]
obstacles:
  - name: cupboard_side_neg_y
    type: mesh
    file: meshes/cube.stl
    scale: [0.72058, 0.12, 0.72484]
    center: [0.427, -1.0847, 1.1974]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: cupboard_side_pos_y
    type: mesh
    file: meshes/cube.stl
    scale: [0.72058, 0.12, 0.72484]
    center: [0.427, 0.48791, 1.1974]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: cupboard_top
    type: mesh
    file: meshes/cube.stl
    scale: [0.72058, 1.69258, 0.06]
    center: [0.427, -0.29838, 1.5298]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: cupboard_shelf
    type: mesh
    file: meshes/cube.stl
    scale: [0.72058, 1.69258, 0.06]
    center: [0.427, -0.29838, 1.2074]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: cupboard_bottom
    type: mesh
    file: meshes/cube.stl
    scale: [0.72058, 1.69258, 0.06]
    center: [0.427, -0.29838, 0.86498]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: cupboard_back
    type: mesh
    file: meshes/cube.stl
    scale: [0.12, 1.69258, 0.72484]
    center: [0.72729, -0.29838, 1.2074]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: cupboard_door_l
    type: mesh
    file: meshes/cube.stl
    scale: [0.065046, 0.84512, 0.72484]
    center: [-0.20911, 0.86968, 1.2009]
    rotation: [[-0.70706, 0.70716, 0], [-0.70716, -0.70706, 0], [0, 0, 1]]
  - name: cupboard_door_r
    type: mesh
    file: meshes/cube.stl
    scale: [0.075296, 0.84514, 0.72488]
    center: [-0.20549, -1.4701, 1.2009]
    rotation: [[-0.70706, -0.70716, 0], [0.70716, -0.70706, 0], [0, 0, 1]]
  - name: dishwasher_door
    type: mesh
    file: meshes/cube.stl
    scale: [0.04747, 0.82756, 0.83104]
    center: [-0.47232, -0.77127, -0.48346]
    rotation: [[0, 0, -1], [0, 1, 0], [1, 0, 0]]
  - name: counter_body
    type: mesh
    file: meshes/cube.stl
    scale: [0.82756, 1.685, 0.87472]
    center: [0.35698, 0.425, -0.066059]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: dishwasher_side_neg_y
    type: mesh
    file: meshes/cube.stl
    scale: [0.82756, 0.06, 0.87472]
    center: [0.35698, -1.1546, -0.066059]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: dishwasher_top
    type: mesh
    file: meshes/cube.stl
    scale: [0.82756, 0.76712, 0.12]
    center: [0.35698, -0.80106, 0.31136]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: dishwasher_rack
    type: mesh
    file: meshes/cube.stl
    scale: [0.82756, 0.76712, 0.05]
    center: [0.35698, -0.80106, -0.055]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
  - name: dishwasher_bottom
    type: mesh
    file: meshes/cube.stl
    scale: [0.82756, 0.76712, 0.06]
    center: [0.35698, -0.80106, -0.47336]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
