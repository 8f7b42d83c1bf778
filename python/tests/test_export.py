"""Exports for execution from Python: the same text as `knotspan export`, and what verify --csv reads back."""
import subprocess

import pytest

import knotspan


@pytest.mark.parametrize("fmt,ext,text", [("csv", "csv", lambda p: p.to_csv()),
                                          ("ros2", "yaml", lambda p: p.to_ros2()),
                                          ("urscript", "script", lambda p: p.to_urscript())])
def test_export_is_the_clis_and_verifies(plan0, tmp_path, knotspan_cli, fmt, ext, text):
    mine = tmp_path / f"python.{ext}"
    mine.write_text(text(plan0))
    (tmp_path / "trajectory.json").write_text(plan0.to_json())
    theirs = tmp_path / f"cli.{ext}"
    subprocess.run([knotspan_cli, "export", str(tmp_path / "trajectory.json"), "--format", fmt, "--out", str(theirs)],
                   check=True, capture_output=True)
    def body(path):  # the CLI's comments name the file it read
        return [line for line in path.read_text().splitlines() if not line.startswith("#")]

    assert body(mine) == body(theirs)
    run = subprocess.run([knotspan_cli, "verify", "--csv", str(mine), "--no-plot", "--out", str(tmp_path / "v")],
                         capture_output=True, text=True)
    assert run.returncode == 0, run.stdout + run.stderr


def test_bad_export_options_are_input_errors(plan0):
    with pytest.raises(knotspan.InputError, match="gain: must be in"):
        plan0.to_urscript(gain=5)
    with pytest.raises(knotspan.InputError, match="rate"):
        plan0.to_ros2(rate=0)
