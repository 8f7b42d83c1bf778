#!/usr/bin/env python3
"""Writes models/ur3e.*, models/ur10e.*, models/ur16e.* (URDF + side file + SRDF) for knotspan.

Written for knotspan; no third-party file is copied. Every number below names its source:

[DH]  Universal Robots, "DH Parameters for calculations of kinematics and dynamics" (support article,
      universal-robots.com/articles/ur/application-installation/dh-parameters-for-calculations-of-kinematics-and-dynamics/):
      a2, a3, d1, d4, d5, d6 per robot, link masses and centres of mass in the DH link frames.
[DS]  Universal Robots e-Series datasheets / user manuals (UR3e, UR10e, UR16e, version 5.x): joint working range
      (+-360 deg; UR3e wrist 3 "infinite"), maximum joint speeds, reach, footprint diameter.
[TQ]  Universal Robots support article "Max. joint torques" (joint sizes 0..4: 12, 28, 56, 150, 330 N m), as also
      used for max_effort in ros-industrial's ur_description joint_limits (numbers only).
[UR5E] this repository's models/ur5e.* (the paper's UR5e: capsules, solid-cylinder inertias, 13.96 rad/s^2).

Run from the repository root:  python3 scripts/gen_ur_models.py
"""
import math
import os

PI = math.pi

# ----------------------------------------------------------------------------------------------------------------
# Per-robot data.
# d1, a2, a3, d4, d5, d6 [m] and masses [kg] / centres of mass [m, DH link frame] from [DH].
# vel [rad/s] from [DS]; effort [N m] from [TQ]; reach and footprint [m] from [DS].
ROBOTS = {
    "ur3e": dict(
        title="UR3e",
        d1=0.15185, a2=-0.24355, a3=-0.2132, d4=0.13105, d5=0.08535, d6=0.0921,
        mass=[1.98, 3.4445, 1.437, 0.871, 0.805, 0.261],
        com_dh=[(0, -0.02, 0), (0.13, 0, 0.1157), (0.05, 0, 0.0238), (0, 0, 0.01), (0, 0, 0.01), (0, 0, -0.02)],
        # [DS]: base/shoulder/elbow 180 deg/s, wrists 360 deg/s.
        vel=[PI, PI, PI, 2 * PI, 2 * PI, 2 * PI],
        # [TQ]: base, shoulder size 2 (56), elbow size 1 (28), wrists size 0 (12).
        effort=[56.0, 56.0, 28.0, 12.0, 12.0, 12.0],
        reach=0.500, footprint=0.128),
    "ur10e": dict(
        title="UR10e",
        d1=0.1807, a2=-0.6127, a3=-0.57155, d4=0.17415, d5=0.11985, d6=0.11655,
        mass=[7.369, 13.051, 3.989, 2.1, 1.98, 0.615],
        com_dh=[(0.021, 0.0, 0.027), (0.38, 0.0, 0.158), (0.24, 0.0, 0.068), (0.0, 0.007, 0.018),
                (0.0, 0.007, 0.018), (0.0, 0.0, -0.026)],
        # [DS]: base/shoulder 120 deg/s, elbow and wrists 180 deg/s.
        vel=[2 * PI / 3, 2 * PI / 3, PI, PI, PI, PI],
        # [TQ]: base, shoulder size 4 (330), elbow size 3 (150), wrists size 2 (56).
        effort=[330.0, 330.0, 150.0, 56.0, 56.0, 56.0],
        reach=1.300, footprint=0.190),
    "ur16e": dict(
        title="UR16e",
        d1=0.1807, a2=-0.4784, a3=-0.36, d4=0.17415, d5=0.11985, d6=0.11655,
        mass=[7.369, 10.45, 4.321, 2.18, 2.033, 0.907],
        com_dh=[(0.0, -0.016, 0.030), (0.302, 0.0, 0.160), (0.194, 0.0, 0.065), (0.0, -0.009, 0.011),
                (0.0, 0.018, 0.012), (0.0, 0.0, -0.044)],
        # [DS]: base/shoulder 120 deg/s, elbow and wrists 180 deg/s.
        vel=[2 * PI / 3, 2 * PI / 3, PI, PI, PI, PI],
        # [TQ]: same joint sizes as the UR10e.
        effort=[330.0, 330.0, 150.0, 56.0, 56.0, 56.0],
        reach=0.900, footprint=0.190),
}

# The UR5e reference the scaled numbers are derived from ([UR5E] and [DH]).
UR5E = dict(d1=0.1625, a2=-0.425, a3=-0.3922, d4=0.1333, d5=0.0997, d6=0.0996, footprint=0.149)

JOINTS = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint",
          "wrist_3_joint"]
LINKS = ["shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link", "wrist_3_link"]
# UR5e reference acceleration ([UR5E], the paper) and the speed it goes with: 13.96 / pi = 4.44 1/s.
UR5E_ACC, UR5E_VEL = 13.96, PI


def f(x):
    """Shortest exact-enough decimal for a number."""
    s = repr(float(x))
    return "0" if s in ("0.0", "-0.0") else s


def urdf_com(r):
    """Centres of mass from UR's DH link frames [DH] into the ros-industrial-style URDF link frames.

    The URDF chain (like models/ur5e.urdf) differs from the DH frames by fixed rotations; the mapping is
    the one ros-industrial documents for its e-series physical_parameters (model.x, -model.z, model.y ...):
      shoulder:  (x, -z, y)          upper arm: (x + a2, y, z)     forearm: (x + a3, y, z)
      wrist 1:   (x, -z, y)          wrist 2:   (x, z, -y)         wrist 3: (x, y, z)
    Checked against models/ur5e numbers: UR5e shoulder (0, -0.02561, 0.00193) -> (0, -0.00193, -0.02561).
    """
    c = r["com_dh"]
    return [
        (c[0][0], -c[0][2], c[0][1]),
        (c[1][0] + r["a2"], c[1][1], c[1][2]),
        (c[2][0] + r["a3"], c[2][1], c[2][2]),
        (c[3][0], -c[3][2], c[3][1]),
        (c[4][0], c[4][2], -c[4][1]),
        (c[5][0], c[5][1], c[5][2]),
    ]


def scales(r):
    return dict(
        p=r["footprint"] / UR5E["footprint"],  # proximal housings (base, shoulder, elbow): footprint diameter ratio
        w=r["d5"] / UR5E["d5"],                # wrist housings: d5 is the wrist housing offset
        w6=r["d6"] / UR5E["d6"],               # tool flange offset
        d4=r["d4"] / UR5E["d4"],               # shoulder-to-wrist lateral offset (upper arm tube height)
        la=abs(r["a2"]) / abs(UR5E["a2"]),     # upper arm length
        lf=abs(r["a3"]) / abs(UR5E["a3"]),     # forearm length
    )


def cylinder(m, rad, h):
    """Solid cylinder about its centre, axis z: the xacro's formula, as in models/ur5e.urdf."""
    ixx = 0.0833333 * m * (3 * rad * rad + h * h)
    return ixx, ixx, 0.5 * m * rad * rad


def write_urdf(name, r, path):
    s = scales(r)
    com = urdf_com(r)
    # Cylinder sizes (radius, length) for the inertias: UR5e's xacro values ([UR5E]: shoulder 0.06 x 0.15,
    # upper arm 0.06 x a2, forearm 0.06 x a3, wrists 0.06 x 0.12, wrist 3 0.0375 x 0.0458) scaled like the capsules.
    cyl = [
        (0.06 * s["p"], 0.15 * s["d4"]),
        (0.06 * s["p"], abs(r["a2"])),
        (0.06 * s["p"], abs(r["a3"])),
        (0.06 * s["w"], 0.12 * s["w"]),
        (0.06 * s["w"], 0.12 * s["w"]),
        (0.0375 * s["w"], 0.0458 * s["w6"]),
    ]
    along_link = [False, True, True, False, False, False]  # upper arm and forearm cylinders lie along x
    lines = []
    w = lines.append
    w('<?xml version="1.0"?>')
    w(f'<!-- {r["title"]} for knotspan, generated by scripts/gen_ur_models.py (edit that script, not this file).')
    w('     Kinematic chain and link/joint names as models/ur5e.urdf (the ros-industrial UR convention), with the')
    w(f'     {r["title"]} DH lengths of Universal Robots\' "DH Parameters for calculations of kinematics and dynamics":')
    w(f'     d1={r["d1"]}, a2={r["a2"]}, a3={r["a3"]}, d4={r["d4"]}, d5={r["d5"]}, d6={r["d6"]} m (nominal, uncalibrated).')
    w('     Masses and centres of mass: the same UR article (centres mapped from its DH link frames into these URDF')
    w('     frames, see urdf_com() in the script). Inertias: UR publishes none for this robot, so each link is a')
    w('     solid cylinder about its centre of mass (the formula of models/ur5e.urdf), radius/length = the UR5e')
    w('     cylinders scaled by this arm\'s link lengths and housing sizes (see the script) - an approximation.')
    w('     Limits: position +-2 pi (elbow +-pi as in ur5e.urdf: the datasheet allows +-360 deg but the arm hits')
    w('     itself beyond +-pi), velocity from the e-Series datasheet, effort from UR\'s "Max. joint torques"')
    w('     per joint size. Primitive visual geometry only; collision capsules are in the side file. -->')
    w(f'<robot name="{name}">')
    w('  <mujoco>')
    w('    <compiler angle="radian" fusestatic="false" discardvisual="false" inertiafromgeom="false" strippath="false"/>')
    w('  </mujoco>')
    w('')
    w('  <material name="ur_grey"><color rgba="0.70 0.72 0.75 1"/></material>')
    w('  <material name="ur_blue"><color rgba="0.25 0.45 0.75 1"/></material>')
    w('')
    w('  <link name="base_link"/>')
    w('  <!-- The base never moves: its mass enters no joint torque (4.0 kg as in ur5e.urdf, for MuJoCo only). -->')
    rb = 0.075 * s["p"]
    bi = cylinder(4.0, rb, 0.05)
    w('  <link name="base_link_inertia">')
    w(f'    <visual><origin xyz="0 0 0.025" rpy="0 0 0"/><geometry><cylinder radius="{f(rb)}" length="0.05"/></geometry><material name="ur_grey"/></visual>')
    w(f'    <inertial><mass value="4.0"/><origin xyz="0 0 0.025" rpy="0 0 0"/>')
    w(f'      <inertia ixx="{f(bi[0])}" ixy="0" ixz="0" iyy="{f(bi[1])}" iyz="0" izz="{f(bi[2])}"/></inertial>')
    w('  </link>')
    zu = 0.1375 * s["d4"]  # upper-arm tube height (UR5e 0.1375, [UR5E]) scaled by d4
    zf = 0.0085 * s["d4"]  # forearm tube height (UR5e 0.0085)
    visuals = [
        [((0, 0, 0), (0, 0, 0), 0.06 * s["p"], 0.15 * s["d4"], "ur_blue")],
        [((r["a2"] / 2, 0, zu), (0, PI / 2, 0), 0.054 * s["p"], abs(r["a2"]), "ur_grey"),
         ((0, 0, zu), (0, 0, 0), 0.06 * s["p"], 0.12 * s["d4"], "ur_blue")],
        [((r["a3"] / 2, 0, zf), (0, PI / 2, 0), 0.045 * s["w"], abs(r["a3"]), "ur_grey"),
         ((0, 0, 0.07 * s["d4"]), (0, 0, 0), 0.06 * s["p"], 0.14 * s["d4"], "ur_blue")],
        [((0, 0, -0.06 * s["w"]), (0, 0, 0), 0.045 * s["w"], 0.12 * s["w"], "ur_blue")],
        [((0, 0, -0.05 * s["w"]), (0, 0, 0), 0.045 * s["w"], 0.1 * s["w"], "ur_blue")],
        [((0, 0, -0.0229 * s["w6"]), (0, 0, 0), 0.0375 * s["w"], 0.0458 * s["w6"], "ur_grey")],
    ]
    for i, link in enumerate(LINKS):
        m = r["mass"][i]
        ix = cylinder(m, *cyl[i])
        rpy = "0 1.5707963267948966 0" if along_link[i] else "0 0 0"
        w(f'  <link name="{link}">')
        for (xyz, vr, rad, ln, mat) in visuals[i]:
            w(f'    <visual><origin xyz="{" ".join(f(v) for v in xyz)}" rpy="{" ".join(f(v) for v in vr)}"/>'
              f'<geometry><cylinder radius="{f(rad)}" length="{f(ln)}"/></geometry><material name="{mat}"/></visual>')
        w(f'    <!-- mass {m} kg and centre of mass: UR DH article (DH frame {com_dh_str(r, i)}); cylinder {f(round(cyl[i][0], 6))} x {f(round(cyl[i][1], 6))} m -->')
        w(f'    <inertial><mass value="{f(m)}"/><origin xyz="{" ".join(f(round(v, 9)) for v in com[i])}" rpy="{rpy}"/>')
        w(f'      <inertia ixx="{f(ix[0])}" ixy="0" ixz="0" iyy="{f(ix[1])}" iyz="0" izz="{f(ix[2])}"/></inertial>')
        w('  </link>')
    w('  <link name="flange"/>')
    w('  <link name="tool0"/>')
    w('')
    origins = [
        ("base_link_inertia", (0, 0, r["d1"]), (0, 0, 0)),
        ("shoulder_link", (0, 0, 0), (PI / 2, 0, 0)),
        ("upper_arm_link", (r["a2"], 0, 0), (0, 0, 0)),
        ("forearm_link", (r["a3"], 0, r["d4"]), (0, 0, 0)),
        ("wrist_1_link", (0, -r["d5"], 0), (PI / 2, 0, 0)),
        ("wrist_2_link", (0, r["d6"], 0), (PI / 2, PI, PI)),
    ]
    w('  <joint name="base_link-base_link_inertia" type="fixed">')
    w('    <parent link="base_link"/><child link="base_link_inertia"/>')
    w('    <origin xyz="0 0 0" rpy="0 0 3.141592653589793"/>')
    w('  </joint>')
    comments = ["d1", "shoulder roll pi/2", "a2", "a3 and d4", "-d5, roll pi/2", "d6, rpy (pi/2, pi, pi)"]
    for i, j in enumerate(JOINTS):
        parent, xyz, rpy = origins[i]
        lo, hi = (-PI, PI) if j == "elbow_joint" else (-2 * PI, 2 * PI)
        w(f'  <joint name="{j}" type="revolute">  <!-- origin: {comments[i]} -->')
        w(f'    <parent link="{parent}"/><child link="{LINKS[i]}"/>')
        w(f'    <origin xyz="{" ".join(f(v) for v in xyz)}" rpy="{" ".join(f(v) for v in rpy)}"/>')
        w('    <axis xyz="0 0 1"/>')
        w(f'    <limit lower="{f(lo)}" upper="{f(hi)}" effort="{f(r["effort"][i])}" velocity="{f(r["vel"][i])}"/>')
        w('  </joint>')
    w('  <joint name="wrist_3-flange" type="fixed">')
    w('    <parent link="wrist_3_link"/><child link="flange"/>')
    w('    <origin xyz="0 0 0" rpy="0 -1.5707963267948966 -1.5707963267948966"/>')
    w('  </joint>')
    w('  <joint name="flange-tool0" type="fixed">')
    w('    <parent link="flange"/><child link="tool0"/>')
    w('    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>')
    w('  </joint>')
    w('</robot>')
    with open(path, "w") as out:
        out.write("\n".join(lines) + "\n")


def com_dh_str(r, i):
    return "(" + ", ".join(f(v) for v in r["com_dh"][i]) + ")"


def write_side(name, r, path):
    s = scales(r)
    zu = 0.1375 * s["d4"]
    zf = 0.0085 * s["d4"]
    caps = [
        ("shoulder", "shoulder_link", (0, 0, 0), (0, -0.15 * s["d4"], 0), 0.09 * s["p"]),
        ("upper_arm", "upper_arm_link", (r["a2"] + 0.005 * s["la"], 0, zu), (0, 0, zu), 0.06 * s["p"]),
        ("elbow", "forearm_link", (0, 0, 0.02 * s["d4"]), (0, 0, 0.18 * s["d4"]), 0.065 * s["p"]),
        ("forearm", "forearm_link", (r["a3"] + 0.019044 * s["lf"], 0, zf), (0, 0, zf), 0.05 * s["w"]),
        ("wrist_1_axial", "wrist_1_link", (0, 0, 0), (0, 0, -0.155 * s["w"]), 0.0425 * s["w"]),
        ("wrist_1_cross", "wrist_1_link", (0, 0.03 * s["w"], 0), (0, -0.1 * s["w"], 0), 0.0425 * s["w"]),
        ("wrist_3", "wrist_3_link", (0, 0, -0.14 * s["w6"]), (0, 0, -0.01 * s["w6"]), 0.038 * s["w"]),
    ]
    acc = [UR5E_ACC * v / UR5E_VEL for v in r["vel"]]
    L = []
    w = L.append
    w(f"# knotspan side file for {name}.urdf, generated by scripts/gen_ur_models.py (edit the script, not this file).")
    w("# Capsules: the paper's UR5e capsules (models/ur5e.collision.yaml) scaled to this arm: positions along the")
    w("# upper arm / forearm by a2 / a3, heights by d4, wrist offsets and radii by d5 (wrist housing size), tool")
    w("# offsets by d6, proximal radii (shoulder, upper arm, elbow, base) by the datasheet footprint diameter")
    w(f"# ({r['footprint'] * 1000:.0f} mm vs the UR5e's 149 mm). Scale factors: " +
      ", ".join(f"{k} {v:.4f}" for k, v in s.items()) + ".")
    w("# Acceleration limits: Universal Robots publishes none per joint. The paper uses 13.96 rad/s^2 for the UR5e,")
    w("# whose joints all run at pi rad/s: we keep that ratio a_max / v_max = 13.96 / pi = 4.44 1/s per joint (every")
    w("# joint reaches its datasheet top speed in 0.225 s, as the paper's UR5e does). TCP speed limit 1.0 m/s (paper).")
    w(f"srdf: {name}.srdf")
    w("base_link: base_link")
    w("tip_link: tool0")
    w("tcp:")
    w("  link: tool0")
    w("  point: [0, 0, 0]")
    w("  speed_limit: 1.0            # m/s")
    w("acceleration_limits:          # rad/s^2 = 4.44 1/s x the joint's velocity limit")
    for j, a in zip(JOINTS, acc):
        w(f"  {j}: {round(a, 4)}")
    w("capsules:")
    for (n, link, p1, p2, rad) in caps:
        w(f"  - {{name: {n}, link: {link}, p1: [{', '.join(f(round(v, 6)) for v in p1)}], "
          f"p2: [{', '.join(f(round(v, 6)) for v in p2)}], radius: {f(round(rad, 5))}}}")
    w("spheres:")
    w("  # self_only: checked against the robot's own capsules, never against the scene (it sits on the mount).")
    w(f"  - {{name: base, link: base_link_inertia, center: [0, 0, {f(round(0.0325 * s['p'], 5))}], "
      f"radius: {f(round(0.09 * s['p'], 5))}, self_only: true}}")
    with open(path, "w") as out:
        out.write("\n".join(L) + "\n")


def write_srdf(name, r, path):
    src = open("models/ur5e.srdf").read()
    body = src[src.index("<robot"):]
    body = body.replace('<robot name="ur5e">', f'<robot name="{name}">')
    head = (f'<?xml version="1.0"?>\n<!-- Self-collision filter for knotspan\'s {r["title"]}, generated by '
            'scripts/gen_ur_models.py: the same link pairs as models/ur5e.srdf\n     (same link names, same capsule '
            'layout scaled to this arm; see that file for why two MoveIt "Never" pairs stay enabled). -->\n')
    with open(path, "w") as out:
        out.write(head + body)


if __name__ == "__main__":
    os.makedirs("models", exist_ok=True)
    for name, r in ROBOTS.items():
        write_urdf(name, r, f"models/{name}.urdf")
        write_side(name, r, f"models/{name}.collision.yaml")
        write_srdf(name, r, f"models/{name}.srdf")
        print("wrote", name)
