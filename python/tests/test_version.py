"""knotspan.__version__ is the one version of CMakeLists.txt's project(knotspan VERSION x.y.z), the one
`knotspan --version` prints, and Plan.to_json() (the trajectory.json format) records it."""
import json
import os
import re
import subprocess

import knotspan

ROOT = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))


def cmake_project_version():
    with open(os.path.join(ROOT, "CMakeLists.txt")) as f:
        return re.search(r"project\(knotspan VERSION (\d+\.\d+\.\d+)", f.read()).group(1)


def cli():
    return os.environ.get("KNOTSPAN_CLI") or os.path.join(os.path.dirname(knotspan.__file__), "..", "..", "apps",
                                                          "knotspan")


def test_the_module_version_is_the_cmake_project_version():
    assert knotspan.__version__ == cmake_project_version()


def test_the_module_and_the_command_report_the_same_version():
    out = subprocess.run([cli(), "--version"], check=True, capture_output=True, text=True).stdout
    assert out == "knotspan %s\n" % knotspan.__version__


def test_a_plan_written_as_trajectory_json_records_the_version(plan0):
    record = json.loads(plan0.to_json())
    assert record["knotspan_version"] == knotspan.__version__
    assert knotspan.Plan.from_json(plan0.to_json()).duration == plan0.duration
