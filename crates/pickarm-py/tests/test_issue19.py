"""Issue 19 in Python: the bindings check what the CLI checks, never scramble or
silently change an input, stop on Ctrl-C, and answer the reachability questions as the
CLI does (each configuration once, turns on request, a tool frame on a URDF arm).
Run with the rest: crates/pickarm-py/ci.sh."""
from __future__ import annotations

import os
import signal
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import pickarm

ROOT = Path(__file__).resolve().parents[3]
URDF = ROOT / "crates/pickarm-core/tests/fixtures/urdf"


def test_fk_batch_refuses_a_fortran_ordered_out():
    m = pickarm.Model("eggplant")
    qs = np.zeros((5, 4))
    out = np.zeros((5, 4, 4), order="F")
    with pytest.raises(ValueError, match="C-contiguous"):
        m.fk_batch(qs, out=out)
    good = np.zeros((5, 4, 4))
    m.fk_batch(qs, out=good)
    assert np.allclose(good[0], m.fk(qs[0]))


@pytest.mark.parametrize("bad", [float("nan"), 1e300, 2.0**62, float("inf")])
def test_joint_values_the_cli_refuses_are_refused(bad):
    m = pickarm.Model("eggplant")
    q = [0.0, bad, 0.0, 0.0]
    for call in (m.fk, m.jacobian, m.frames):
        with pytest.raises(ValueError):
            call(q)
    with pytest.raises(ValueError, match="configuration 1"):
        m.fk_batch(np.array([[0.0, 0.0, 0.0, 0.0], q]))


def test_complex_input_is_refused_not_truncated():
    m = pickarm.Model("eggplant")
    with pytest.raises(ValueError, match="complex"):
        m.fk(np.array([0, 0.1 + 1j, 0, 0]))
    with pytest.raises(ValueError, match="complex"):
        m.fk([0, 0.1 + 1j, 0, 0])


def test_a_batch_beyond_the_limit_is_refused_before_any_copy():
    m = pickarm.Model("eggplant")
    huge = np.broadcast_to(np.zeros(4), (10_000_001, 4))  # no memory behind it
    with pytest.raises(ValueError, match="more than the limit"):
        m.fk_batch(huge)


def test_expr_samples_are_capped_as_in_the_cli():
    times = np.broadcast_to(np.zeros(1), (1_000_001,))
    with pytest.raises(ValueError, match="more than the limit"):
        pickarm.expr("sin(time)", times)


def test_ur5_lists_each_configuration_once_and_turns_on_request():
    m = pickarm.Model(URDF / "ur5/ur5_robot.urdf", tip="tool0")
    q = np.array([0.3, -1.0, 1.2, -0.5, 1.1, 0.2])
    pose = m.fk(q)
    rpy = [np.arctan2(pose[2, 1], pose[2, 2]), -np.arcsin(pose[2, 0]), np.arctan2(pose[1, 0], pose[0, 0])]
    sols = m.ik(pose[:3, 3], rpy=rpy)
    assert len(sols) == 8
    with_turns = m.ik(pose[:3, 3], rpy=rpy, turns=True)
    assert len(with_turns) == 8
    for s in with_turns:
        # +-2 pi on five joints, +-pi on the elbow: 2^5 - 1 copies of each.
        assert len(s["turns"]) == 31
        for copy in s["turns"]:
            assert np.allclose(m.fk(np.array(copy)), m.fk(s["joints"]), atol=1e-9)


def test_a_tool_frame_on_a_urdf_arm():
    plain = pickarm.Model(URDF / "ur5/ur5_robot.urdf", tip="tool0")
    tooled = pickarm.Model(URDF / "ur5/ur5_robot.urdf", tip="tool0", tool=[0, 0, 0.1, 0, 0, 0])
    q = np.zeros(6)
    p0, p1 = plain.fk(q), tooled.fk(q)
    # 0.1 m further along the tip's z axis.
    assert np.allclose(p1[:3, 3], p0[:3, 3] + 0.1 * p0[:3, 2], atol=1e-12)
    with pytest.raises(ValueError):
        pickarm.Model("eggplant", tool=[0, 0, 0.1, 0, 0, 0])


def test_ctrl_c_interrupts_a_long_workspace_call():
    m = pickarm.Model("eggplant")
    timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
    timer.start()
    started = time.monotonic()
    with pytest.raises(KeyboardInterrupt):
        m.workspace(samples=300_000_000)
    assert time.monotonic() - started < 10.0
    timer.cancel()
