# The paper's 64 kitchen tasks: every start to every goal, task index = 8*start + goal, stop-to-stop.
# Joint order is 'joints'; values in radians in the URDF's own convention. Format: see scenes/README.md.
joints: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
states:
  start0: {q: [1.94822, 0.473555, -0.0255247, -0.448375, 0.370356, -3.12883]}
  start1: {q: [2.4316, 0.0965, 1.1824, 1.8626, -0.8567, 0.025]}
  start2: {q: [-0.704868, 2.17507, 0.834305, 0.132228, 2.27799, 0.00328674]}
  start3: {q: [-0.819005, 2.50686, 0.344732, -2.85083, -2.39379, -2.93992]}
  start4: {q: [2.04549, 0.675615, 0.137326, -0.814844, 0.449157, -3.08683]}
  start5: {q: [2.3499, 1.44305, -1.11122, -0.333013, 0.751039, -3.09482]}
  start6: {q: [2.36232, 1.06656, -0.132829, -0.933749, 0.788944, -3.13519]}
  start7: {q: [2.22452, 1.15771, -0.467326, -0.690436, 0.641695, -3.12205]}
  goal0: {q: [2.5825, 0.07, -0.3892, 0.3196, 0.9927, -3.17328]}
  goal1: {q: [0.1706, -2.534, -1.2649, -2.4857, -1.4118, 2.9011]}
  goal2: {q: [0.3572, 2.9674, 0.4629, 2.8527, -1.217, 3.1408]}
  goal3: {q: [-0.0436368, -2.65335, 0.593745, 2.05947, -1.61882, -3.12196]}
  goal4: {q: [-2.6558, -0.6703, 0.0599, -2.5311, -2.0486, -0.0127]}
  goal5: {q: [3.12394, -0.553571, -0.509807, 1.06314, 1.52902, -3.10058]}
  goal6: {q: [2.4552, -0.1792, -1.0268, -1.9354, -0.8723, -0.0198]}
  goal7: {q: [2.14686, -0.283198, -0.264971, -2.59327, -0.566506, -0.0169222]}
tasks:
  - {name: start0_goal0, start: start0, goal: goal0}
  - {name: start0_goal1, start: start0, goal: goal1}
  - {name: start0_goal2, start: start0, goal: goal2}
  - {name: start0_goal3, start: start0, goal: goal3}
  - {name: start0_goal4, start: start0, goal: goal4}
  - {name: start0_goal5, start: start0, goal: goal5}
  - {name: start0_goal6, start: start0, goal: goal6}
  - {name: start0_goal7, start: start0, goal: goal7}
  - {name: start1_goal0, start: start1, goal: goal0}
  - {name: start1_goal1, start: start1, goal: goal1}
  - {name: start1_goal2, start: start1, goal: goal2}
  - {name: start1_goal3, start: start1, goal: goal3}
  - {name: start1_goal4, start: start1, goal: goal4}
  - {name: start1_goal5, start: start1, goal: goal5}
  - {name: start1_goal6, start: start1, goal: goal6}
  - {name: start1_goal7, start: start1, goal: goal7}
  - {name: start2_goal0, start: start2, goal: goal0}
  - {name: start2_goal1, start: start2, goal: goal1}
  - {name: start2_goal2, start: start2, goal: goal2}
  - {name: start2_goal3, start: start2, goal: goal3}
  - {name: start2_goal4, start: start2, goal: goal4}
  - {name: start2_goal5, start: start2, goal: goal5}
  - {name: start2_goal6, start: start2, goal: goal6}
  - {name: start2_goal7, start: start2, goal: goal7}
  - {name: start3_goal0, start: start3, goal: goal0}
  - {name: start3_goal1, start: start3, goal: goal1}
  - {name: start3_goal2, start: start3, goal: goal2}
  - {name: start3_goal3, start: start3, goal: goal3}
  - {name: start3_goal4, start: start3, goal: goal4}
  - {name: start3_goal5, start: start3, goal: goal5}
  - {name: start3_goal6, start: start3, goal: goal6}
  - {name: start3_goal7, start: start3, goal: goal7}
  - {name: start4_goal0, start: start4, goal: goal0}
  - {name: start4_goal1, start: start4, goal: goal1}
  - {name: start4_goal2, start: start4, goal: goal2}
  - {name: start4_goal3, start: start4, goal: goal3}
  - {name: start4_goal4, start: start4, goal: goal4}
  - {name: start4_goal5, start: start4, goal: goal5}
  - {name: start4_goal6, start: start4, goal: goal6}
  - {name: start4_goal7, start: start4, goal: goal7}
  - {name: start5_goal0, start: start5, goal: goal0}
  - {name: start5_goal1, start: start5, goal: goal1}
  - {name: start5_goal2, start: start5, goal: goal2}
  - {name: start5_goal3, start: start5, goal: goal3}
  - {name: start5_goal4, start: start5, goal: goal4}
  - {name: start5_goal5, start: start5, goal: goal5}
  - {name: start5_goal6, start: start5, goal: goal6}
  - {name: start5_goal7, start: start5, goal: goal7}
  - {name: start6_goal0, start: start6, goal: goal0}
  - {name: start6_goal1, start: start6, goal: goal1}
  - {name: start6_goal2, start: start6, goal: goal2}
  - {name: start6_goal3, start: start6, goal: goal3}
  - {name: start6_goal4, start: start6, goal: goal4}
  - {name: start6_goal5, start: start6, goal: goal5}
  - {name: start6_goal6, start: start6, goal: goal6}
  - {name: start6_goal7, start: start6, goal: goal7}
  - {name: start7_goal0, start: start7, goal: goal0}
  - {name: start7_goal1, start: start7, goal: goal1}
  - {name: start7_goal2, start: start7, goal: goal2}
  - {name: start7_goal3, start: start7, goal: goal3}
  - {name: start7_goal4, start: start7, goal: goal4}
  - {name: start7_goal5, start: start7, goal: goal5}
  - {name: start7_goal6, start: start7, goal: goal6}
  - {name: start7_goal7, start: start7, goal: goal7}
