"""Forward-kinematics throughput of ``Model.fk_batch`` on the 4-DOF eggplant arm, and
of a Python loop over Pinocchio's ``forwardKinematics`` on the same arm's URDF.

    python crates/pickarm-py/bench/fk_batch_bench.py [--n 1000000] [--repeat 5]

Prints poses per second (best and median of ``--repeat`` timed calls after a warm-up):
``fk_batch`` into a fresh array each call, and into a preallocated ``out=`` array (no
allocation: what a sampling loop reusing its buffer gets). The configurations are
uniform inside the joint limits. When ``pinocchio`` (the ``pin`` package) imports, the
same arm is exported with ``pickarm convert eggplant --to urdf`` (PICKARM_BIN, default
target/release/pickarm; or ``--urdf FILE``), checked to give the same gripper poses, and
timed in a Python loop (``--pin-n`` configurations, default 20000: the loop is slow).
Set RAYON_NUM_THREADS to choose the number of threads fk_batch uses (default: one per
core).
"""
from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import pickarm

ROOT = Path(__file__).resolve().parents[3]


def timed(f, repeat: int) -> list[float]:
    f()  # warm-up: the thread pool, the pages of the buffers
    out = []
    for _ in range(repeat):
        t = time.perf_counter()
        f()
        out.append(time.perf_counter() - t)
    return out


def report(label: str, n: int, times: list[float]) -> float:
    best, median = n / min(times), n / statistics.median(times)
    print(f"{label:<44} best {best / 1e6:8.2f} M poses/s   median {median / 1e6:8.2f} M poses/s")
    return best


def eggplant_urdf(path: str | None) -> str:
    if path:
        return path
    exe = os.environ.get("PICKARM_BIN", str(ROOT / "target" / "release" / "pickarm"))
    out = os.path.join(tempfile.mkdtemp(prefix="pickarm-bench-"), "eggplant.urdf")
    subprocess.run([exe, "convert", "eggplant", "--to", "urdf", "--out", out],
                   check=True, capture_output=True)
    return out


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000, help="configurations per call")
    ap.add_argument("--repeat", type=int, default=5, help="timed calls")
    ap.add_argument("--pin-n", type=int, default=20_000, help="Pinocchio loop iterations")
    ap.add_argument("--urdf", help="URDF of the eggplant arm (default: exported by the CLI)")
    args = ap.parse_args()

    m = pickarm.Model("eggplant")
    lo, hi = m.limits[:, 0], m.limits[:, 1]
    rng = np.random.default_rng(1)
    qs = rng.uniform(lo, hi, size=(args.n, m.dof))
    threads = os.environ.get("RAYON_NUM_THREADS", f"{os.cpu_count()} (all cores)")
    print(f"eggplant arm, {m.dof} joints, n = {args.n}, threads = {threads}")

    fresh = report("pickarm fk_batch (new array per call)", args.n,
                   timed(lambda: m.fk_batch(qs), args.repeat))
    out = np.empty((args.n, 4, 4))
    into = report("pickarm fk_batch(out=preallocated)", args.n,
                  timed(lambda: m.fk_batch(qs, out=out), args.repeat))
    k = min(1000, args.n)
    single = report("pickarm fk (Python loop, one pose per call)", k,
                    timed(lambda: [m.fk(q) for q in qs[:k]], 3))

    try:
        import pinocchio as pin
    except ImportError:
        print("pinocchio not importable: no comparison (pip install pin)")
        return 0
    urdf = eggplant_urdf(args.urdf)
    pm = pin.buildModelFromUrdf(urdf)
    data = pm.createData()
    tip = pm.getFrameId(pm.frames[-1].name)
    # Same arm, same poses: the URDF's joints are the model's, in order.
    for q in qs[:100]:
        pin.framesForwardKinematics(pm, data, q)
        T = data.oMf[tip].homogeneous
        assert np.allclose(T, m.fk(q), atol=1e-9), (T, m.fk(q))
    kp = min(args.pin_n, args.n)
    sub = qs[:kp]

    def pin_loop():
        for q in sub:
            pin.forwardKinematics(pm, data, q)
            pin.updateFramePlacement(pm, data, tip)

    pin_rate = report(f"Pinocchio forwardKinematics (Python loop, n={kp})", kp,
                      timed(pin_loop, 3))

    def pin_joints_only():
        for q in sub:
            pin.forwardKinematics(pm, data, q)

    report("  (forwardKinematics alone, no tip frame)", kp, timed(pin_joints_only, 3))
    print(f"fk_batch / Pinocchio loop: {fresh / pin_rate:.0f}x (new array), "
          f"{into / pin_rate:.0f}x (out=); single fk call: {single / pin_rate:.1f}x")
    return 0


if __name__ == "__main__":
    sys.exit(main())
