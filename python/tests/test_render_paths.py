"""render() to a path that cannot take the video, or with a size or rate out of range, is bad input (InputError)
found before any work (before, a path under a file was a RuntimeError from creating its folder); a failed write
(a full disk) is OutputError and leaves the older file and no temporary."""
import os
import subprocess
import sys
import textwrap

import pytest

import knotspan


def ffmpeg_on_path():
    return any(os.access(os.path.join(d, "ffmpeg"), os.X_OK) for d in os.environ.get("PATH", "").split(":"))


def test_a_path_that_cannot_take_the_video_is_input_error_before_any_work(robot, scene, plan0, tmp_path):
    a_file = tmp_path / "a_file"
    a_file.write_text("not a folder\n")
    (tmp_path / "a_folder").mkdir()
    unwritable = "/proc/1/clip.mp4" if os.geteuid() == 0 else str(tmp_path / "locked" / "clip.mp4")
    if os.geteuid() != 0:
        (tmp_path / "locked").mkdir(mode=0o555)
    for path, says in [(str(a_file / "clip.mp4"), "its folder .*a_file exists and is not a folder"),
                       (str(a_file / "deeper" / "clip.mp4"), "cannot be created: .*a_file is a file, not a folder"),
                       (str(tmp_path / "a_folder"), "is a folder, not a file"),
                       (unwritable, "is not writable"),
                       (str(tmp_path / ("x" * 250 + ".mp4")), "the file name is too long")]:
        with pytest.raises(knotspan.InputError, match=says) as raised:
            knotspan.render(robot, scene, plan0, path, width=64, height=36, fps=10.0)
        assert str(raised.value).startswith(path + ": path: ")
    assert a_file.read_text() == "not a folder\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(
        ["a_file", "a_folder"] + ([] if os.geteuid() == 0 else ["locked"]))


@pytest.mark.parametrize("args, says", [(dict(width=0), "width: must be an even number"),
                                        (dict(height=7), "height: must be an even number"),
                                        (dict(width=4000), r"width: must be an even number in \[2, 1280\]"),
                                        (dict(fps=0.0), r"fps: must be in \[1, 240\]"),
                                        (dict(fps=1e6), r"fps: must be in \[1, 240\]")])
def test_a_size_or_rate_out_of_range_is_input_error(robot, scene, plan0, tmp_path, args, says):
    with pytest.raises(knotspan.InputError, match=says):
        knotspan.render(robot, scene, plan0, str(tmp_path / "clip.mp4"), **{"width": 64, "height": 36, **args})
    assert not os.listdir(tmp_path)


def test_a_full_disk_is_output_error_and_keeps_the_older_video(tmp_path):
    if not ffmpeg_on_path():
        pytest.skip("ffmpeg is not on PATH")
    video = tmp_path / "clip.mp4"
    video.write_bytes(b"the older video")
    # A child process under a file size limit, as a full disk would stop its writes.
    script = textwrap.dedent(f"""
        import resource, signal, knotspan
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        scene = knotspan.shipped_scene("kitchen")
        robot = knotspan.robot_for(scene)
        task = knotspan.load_tasks(knotspan.data_path("scenes/kitchen_tasks.yaml"), robot)[0]
        plan = knotspan.plan(robot, scene, task["start"]["q"], task["goal"]["q"], seed=1)
        resource.setrlimit(resource.RLIMIT_FSIZE, (12000, 12000))
        try:
            knotspan.render(robot, scene, plan, {str(video)!r}, width=480, height=270, fps=10.0)
            print("no error")
        except knotspan.OutputError as e:
            print("OutputError", isinstance(e, OSError), e)
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=300)
    assert done.stdout.startswith("OutputError True cannot write " + str(video)), done.stdout + done.stderr
    assert video.read_bytes() == b"the older video"
    assert [p.name for p in tmp_path.iterdir()] == ["clip.mp4"]
