# A bookshelf of knotspan's own design: the robot stands on a 0.6 m pedestal facing a shelf with three
# compartments (0.37 m high, 0.35 m deep, the top one split by a divider) and a few books, for goals a few
# millimetres from boards, sides and books. World frame: floor at z = 0, x towards the shelf. Units: metres.
# Used by ur10e (bookshelf_tasks_ur10e.yaml) and ur16e (bookshelf_tasks_ur16e.yaml). Format: see scenes/README.md.
name: bookshelf
robot:
  base:
    position: [0, 0, 0.6]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
obstacles:
  - {name: floor,       type: box, center: [0.3, 0, -0.025],    half_extents: [1.2, 1.2, 0.025]}
  - {name: pedestal,    type: box, center: [0, 0, 0.3],         half_extents: [0.15, 0.15, 0.3]}
  - {name: shelf_back,  type: box, center: [0.92, 0, 0.9],      half_extents: [0.02, 0.62, 0.9]}
  - {name: shelf_left,  type: box, center: [0.725, 0.6, 0.9],   half_extents: [0.195, 0.02, 0.9]}
  - {name: shelf_right, type: box, center: [0.725, -0.6, 0.9],  half_extents: [0.195, 0.02, 0.9]}
  - {name: board_1,     type: box, center: [0.725, 0, 0.45],    half_extents: [0.195, 0.58, 0.015]}
  - {name: board_2,     type: box, center: [0.725, 0, 0.85],    half_extents: [0.195, 0.58, 0.015]}
  - {name: board_3,     type: box, center: [0.725, 0, 1.25],    half_extents: [0.195, 0.58, 0.015]}
  - {name: shelf_top,   type: box, center: [0.725, 0, 1.65],    half_extents: [0.195, 0.62, 0.015]}
  - {name: divider,     type: box, center: [0.725, 0, 1.45],    half_extents: [0.195, 0.015, 0.185]}
  - {name: books_a,     type: box, center: [0.8, 0.38, 0.585],  half_extents: [0.1, 0.08, 0.12]}
  - {name: books_b,     type: box, center: [0.8, -0.32, 0.985], half_extents: [0.1, 0.06, 0.12]}
  - {name: book_leaning, type: box, center: [0.8, 0.2, 1.38],   half_extents: [0.1, 0.015, 0.11],
     rotation: {quaternion: [0.9659258, 0.258819, 0, 0]}}
