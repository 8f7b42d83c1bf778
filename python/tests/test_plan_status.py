"""Plan.status, Plan.kkt and the duration bound (docs/status.md): consistent with the verdict, and carried
through trajectory.json."""
import math

import knotspan


def test_status_kkt_and_bound_agree_with_the_verdict(plan0):
    assert plan0.success
    assert plan0.status in ("OPTIMAL", "FEASIBLE")
    k = plan0.kkt
    assert k is not None
    assert k["holds"] == (plan0.status == "OPTIMAL")
    assert k["primal"] <= k["primal_tol"]
    assert k["stationarity_tol"] == 1e-4 and k["complementarity_tol"] == 1e-4
    assert 0 < plan0.duration_lower_bound <= plan0.duration
    assert math.isclose(plan0.duration_ratio, plan0.duration / plan0.duration_lower_bound, rel_tol=1e-12)
    b = plan0.duration_bound
    assert b["lower_s"] == plan0.duration_lower_bound
    assert b["lower_s"] == max(max(b["joint_s"]), b["tcp_s"])
    assert plan0.restoration_used is False


def test_from_json_reads_them_back(plan0):
    back = knotspan.Plan.from_json(plan0.to_json())
    assert back.status == plan0.status
    assert back.kkt == plan0.kkt
    assert back.duration_lower_bound == plan0.duration_lower_bound
    assert back.duration_ratio == plan0.duration_ratio
