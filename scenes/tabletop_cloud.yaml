# tabletop.yaml as a depth camera would give it: the surfaces of its table, back panel, crate, block, bottle
# and ball sampled on a 1 cm grid with 1.5 mm noise (scenes/clouds/tabletop.ply, 61383 points, written by
# scripts/make_tabletop_cloud.py), binned into 2 cm voxels. Same base pose as tabletop.yaml. Task set:
# tabletop_cloud_tasks_ur5e.yaml (goals 2-5 mm from the voxels). Format: see scenes/README.md.
name: tabletop_cloud
robot:
  base:
    position: [0, 0, 0]
    rotation: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
obstacles:
  - {name: scan, type: occupancy, file: clouds/tabletop.ply, voxel_size: 0.02}
