"""Robot.fk, Robot.jacobian and knotspan.clearance: a proper rotation, the Jacobian is the derivative of fk (central
differences), the world frame is the scene's base pose times the base frame, and clearances agree with plans."""
import numpy as np
import pytest

import knotspan


def configurations(robot, n=5, seed=11):
    rng = np.random.default_rng(seed)
    lo, hi = np.maximum(robot.lower, -np.pi), np.minimum(robot.upper, np.pi)
    return [lo + (hi - lo) * rng.random(robot.dof) for _ in range(n)]


@pytest.mark.parametrize("name", ["ur5e", "panda"])
def test_fk_is_a_rigid_pose_and_the_jacobian_is_its_derivative(name):
    robot = knotspan.shipped_robot(name)
    h = 1e-6
    for q in configurations(robot):
        T = robot.fk(q)
        R = T[:3, :3]
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-12)
        np.testing.assert_array_equal(T[3], [0, 0, 0, 1])
        J = robot.jacobian(q)
        assert J.shape == (6, robot.dof)
        for j in range(robot.dof):
            dq = np.zeros(robot.dof)
            dq[j] = h
            plus, minus = robot.fk(q + dq), robot.fk(q - dq)
            np.testing.assert_allclose(J[:3, j], (plus[:3, 3] - minus[:3, 3]) / (2 * h), atol=1e-7)
            W = (plus[:3, :3] @ minus[:3, :3].T - (plus[:3, :3] @ minus[:3, :3].T).T) / 2 / (2 * h)
            np.testing.assert_allclose(J[3:, j], [W[2, 1], W[0, 2], W[1, 0]], atol=1e-7)


def test_the_world_frame_is_the_scene_base_pose(robot, scene):
    # scenes/kitchen.yaml: base at [-0.5, -0.3, 0.35], turned by pi about z.
    base = np.eye(4)
    base[:3, :3] = [[-1, 0, 0], [0, -1, 0], [0, 0, 1]]
    base[:3, 3] = [-0.5, -0.3, 0.35]
    for q in configurations(robot, 3):
        np.testing.assert_allclose(robot.fk(q, scene=scene), base @ robot.fk(q), atol=1e-12)
        J, Jw = robot.jacobian(q), robot.jacobian(q, scene=scene)
        np.testing.assert_allclose(Jw[:3], base[:3, :3] @ J[:3], atol=1e-12)
        np.testing.assert_allclose(Jw[3:], base[:3, :3] @ J[3:], atol=1e-12)
        # The UR5e's TCP is tool0's origin (models/ur5e.collision.yaml: tcp point [0, 0, 0]).
        np.testing.assert_allclose(robot.fk(q, link="tool0"), robot.fk(q), atol=1e-15)


def test_clearance_at_the_ends_of_a_plan_bounds_its_minimum(robot, scene, task0, plan0):
    for state in (task0["start"], task0["goal"]):
        c = knotspan.clearance(robot, scene, state["q"])
        assert c["min_external_m"] > 0 and c["self_m"] > 0
        assert c["min_external_m"] == min(d for d, _ in c["shapes"].values())
        assert c["shapes"][c["nearest_shape"]] == (c["min_external_m"], c["nearest_obstacle"])
        assert c["nearest_obstacle"] in scene.obstacles and len(c["self_pair"]) == 2
        assert plan0.min_clearance <= c["min_external_m"] + 1e-9


def test_query_inputs_are_checked(robot, scene):
    with pytest.raises(knotspan.InputError, match="^q: expected 6 values, got 5"):
        robot.fk([0.0] * 5)
    with pytest.raises(knotspan.InputError, match="^link: 'hand' is not a link of robot"):
        robot.fk([0.0] * 6, link="hand")
    with pytest.raises(knotspan.InputError, match="^q: value 2 is not finite"):
        knotspan.clearance(robot, scene, [0, 0, float("nan"), 0, 0, 0])
    with pytest.raises(knotspan.InputError, match="^q: expected 6 values"):
        robot.jacobian(np.zeros((2, 3)))
