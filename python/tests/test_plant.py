"""verify_plant: the plant study of `knotspan verify --plant` from Python, the same numbers as the CLI's."""
import json
import os
import subprocess

import pytest

import knotspan


def test_the_study_is_the_clis_for_the_same_set_and_seed(robot, scene, plan0, knotspan_cli, tmp_path):
    spec = "payload=0..1,inertia=0.05"
    study = knotspan.verify_plant(robot, scene, plan0, spec, samples=3, seed=4, margins=False)
    assert study["runs"] == 1 + 4 + 3  # nominal, 2^2 corners, samples
    assert study["nominal"]["passed"]
    for run in study["sample_runs"]:
        assert 0.0 <= run["plant"]["payload_kg"] <= 1.0
    traj = tmp_path / "trajectory.json"
    traj.write_text(plan0.to_json())
    r = subprocess.run([knotspan_cli, "verify", str(traj), "--plant", spec, "--samples", "3", "--seed", "4",
                        "--no-margins", "--out", str(tmp_path / "cli")], capture_output=True, text=True)
    assert r.returncode in (0, 4), r.stdout + r.stderr  # 4: some plant failed
    cli = json.load(open(tmp_path / "cli" / "plant.json"))
    assert cli["passed"] == study["passed"]
    assert [s["plant"]["payload_kg"] for s in cli["sample_runs"]] == \
        [s["plant"]["payload_kg"] for s in study["sample_runs"]]
    for a, b in zip(cli["sample_runs"], study["sample_runs"]):
        assert a["max_tcp_tracking_error_m"] == pytest.approx(b["max_tcp_tracking_error_m"], rel=1e-9, abs=1e-12)


@pytest.mark.parametrize("kwargs, names", [
    ({"plant": "mass=1"}, "unknown key 'mass'"),
    ({"plant": "payload=1", "controller": "velocity"}, "unknown controller 'velocity'"),
    ({"plant": "payload=1", "samples": -1}, "samples"),
    ({"plant": "payload=1", "bandwidth_hz": 0.0}, "bandwidth_hz"),
    ({"plant": "payload=1", "tracking": "joint"}, "tracking"),
    ({"plant": "payload=1", "max_tcp_tracking_error": 2e-3}, "max_tcp_tracking_error: is judged only with tracking='tcp'"),
    ({"plant": "payload=1", "tracking": "tcp", "max_tcp_tracking_error": 0.0}, "max_tcp_tracking_error"),
])
def test_bad_arguments_raise_input_error_before_any_run(robot, scene, plan0, kwargs, names):
    with pytest.raises(knotspan.InputError, match=names):
        knotspan.verify_plant(robot, scene, plan0, **kwargs)


def test_the_tracking_rules_judge_what_they_name(robot, scene, plan0):
    # An unmodelled 1 kg sags the TCP past a 0.1 mm bound: the tcp rule fails there, the clearance rule
    # measures the same error and judges the deviation against the plan's clearance instead.
    tcp = knotspan.verify_plant(robot, scene, plan0, "payload=1", samples=0, margins=False, tracking="tcp",
                                max_tcp_tracking_error=1e-4)
    tube = knotspan.verify_plant(robot, scene, plan0, "payload=1", samples=0, margins=False)
    assert tcp["tracking"] == "tcp" and tcp["max_tcp_tracking_error_m"] == 1e-4
    assert tube["tracking"] == "clearance" and tube["max_tcp_tracking_error_m"] is None
    corner = tcp["corners"][0]
    assert corner["first_violation"]["check"] == "tcp_tracking"
    other = tube["corners"][0]
    assert (other.get("first_violation") or {}).get("check") != "tcp_tracking"
    assert other["max_tcp_tracking_error_m"] > 1e-4
    assert 0.0 < other["max_tracking_clearance_ratio"]
