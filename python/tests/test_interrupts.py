"""Class of defect: Ctrl-C during a long C++ call took effect only when the call returned (a plan at K = 2000:
71 s after the key was pressed).
Rule: plan() and replan() run on a thread of their own while the calling thread, every 20 ms, lets Python run
its signal handlers (python/src/interruptible.hpp); a handler that raises (KeyboardInterrupt) cancels the plan
through its deadline, so that every stage, the verdict included, stops at its next check, and the exception is
raised within 0.2 s of the signal. The bound is a latency property: the planner's checks are milliseconds
apart at the largest problem (16 active-set changes of a QP, 8 samples of an evaluation, 64 columns of a
factorisation), and the margin is for unwinding and a loaded machine."""
import os
import signal
import threading
import time

import pytest

import knotspan

LATENCY_S = 0.2

# K and samples at their bounds: the plan runs for ~20 s (and its QPs, verdict and refits are the longest
# steps there are).
LARGEST = dict(num_control=256, samples_per_span=100)


def interrupt_after(seconds):
    """SIGINT to this process after `seconds`, as a Ctrl-C would; returns a list that holds the time sent."""
    sent = []

    def fire():
        sent.append(time.monotonic())
        os.kill(os.getpid(), signal.SIGINT)

    timer = threading.Timer(seconds, fire)
    timer.start()
    return sent, timer


def expect_interrupted(call):
    sent, timer = interrupt_after(0.5)
    try:
        with pytest.raises(KeyboardInterrupt):
            call()
        raised = time.monotonic()
    finally:
        timer.cancel()
    assert sent, "the call returned before the signal"
    assert raised - sent[0] < LATENCY_S, f"KeyboardInterrupt {raised - sent[0]:.3f} s after the signal"


def test_ctrl_c_stops_plan_within_the_latency(robot, scene, task0):
    problem = knotspan.ProblemOptions(**LARGEST)
    expect_interrupted(lambda: knotspan.plan(robot, scene, task0["start"]["q"], task0["goal"]["q"],
                                             problem=problem, time_limit=60.0))


def test_ctrl_c_stops_parallel_attempts_within_the_latency(robot, scene, task0):
    problem = knotspan.ProblemOptions(**LARGEST)
    expect_interrupted(lambda: knotspan.plan(robot, scene, task0["start"]["q"], task0["goal"]["q"],
                                             problem=problem, time_limit=60.0, attempt_threads=2))


def test_ctrl_c_stops_replan_within_the_latency(robot, scene, task0, plan0):
    problem = knotspan.ProblemOptions(**LARGEST)
    expect_interrupted(lambda: knotspan.replan(robot, scene, plan0, task0["start"]["q"], task0["goal"]["q"],
                                               problem=problem, time_limit=60.0))


def test_after_an_interrupt_the_module_plans_as_before(robot, scene, task0, plan0):
    problem = knotspan.ProblemOptions(**LARGEST)
    expect_interrupted(lambda: knotspan.plan(robot, scene, task0["start"]["q"], task0["goal"]["q"],
                                             problem=problem, time_limit=60.0))
    again = knotspan.plan(robot, scene, task0["start"]["q"], task0["goal"]["q"], seed=1)
    assert again.success and again.duration == plan0.duration


def test_a_plan_on_another_thread_is_not_interrupted_and_finishes(robot, scene, task0, plan0):
    # Python delivers signals to its main thread only: a plan on a worker thread runs to its end.
    out = {}
    worker = threading.Thread(target=lambda: out.setdefault(
        "plan", knotspan.plan(robot, scene, task0["start"]["q"], task0["goal"]["q"], seed=1)))
    worker.start()
    worker.join()
    assert out["plan"].success and out["plan"].duration == plan0.duration
