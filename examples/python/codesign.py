"""Co-design of a picking arm on its task, scored on a Dask cluster.

    python examples/python/codesign.py                      # the apple-wall example, 2 local workers
    python examples/python/codesign.py my_study.toml --out runs/a
    python examples/python/codesign.py --scheduler tcp://10.0.0.5:8786   # a real cluster
    python examples/python/codesign.py --check              # also run it here: the same front?

The study (default: crates/pickarm-core/models/examples/apple_wall_study.toml) names a
picking task (a scenario), the design variables (link lengths, the mounting, the joint
speed scale, ...), the objectives and the constraints. ``pickarm.optimize(study,
client)`` runs its NSGA-II search here and maps each generation's new designs over the
cluster (each worker loads the study once); the front is the one ``pickarm optimize
STUDY`` finds on one machine for the same seed, bit for bit. The workers need the study,
scenario and model files at the same paths (a shared file system).

Writes ``front.csv`` (a pandas table of the front, SI) and ``front.png`` (the front over
the first two objectives) into ``--out`` (default ``codesign-out``) and prints the
front, the chosen design and the design as written.
"""
from __future__ import annotations

import argparse
import time
from pathlib import Path
from typing import Any, Optional

import pickarm

ROOT = Path(__file__).resolve().parents[2]
DEFAULT_STUDY = ROOT / "crates" / "pickarm-core" / "models" / "examples" / "apple_wall_study.toml"


def front_table(report: dict[str, Any]):
    """The front as a pandas DataFrame: the variables and metrics (SI), chosen marked."""
    import pandas as pd

    rows = []
    for k, p in enumerate(report["pareto"]):
        row = {"design": p["design"], **p["variables"], **p["metrics"], "feasible": p["feasible"]}
        row["chosen"] = k == report["chosen"]
        rows.append(row)
    return pd.DataFrame(rows)


def plot_front(report: dict[str, Any], path: Path) -> None:
    """The front over the first two objectives (one objective: over the front's order)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    objectives = [o["metric"] for o in report["objectives"]]
    units = {o["metric"]: o["unit"] for o in report["objectives"]}
    senses = {o["metric"]: o["sense"] for o in report["objectives"]}
    front = report["pareto"]

    def y_of(metrics: dict[str, Any], k: int) -> float:
        return metrics[objectives[1]] if len(objectives) > 1 else k

    fig, ax = plt.subplots(figsize=(7, 5))
    xs = [p["metrics"][objectives[0]] for p in front]
    ys = [y_of(p["metrics"], k) for k, p in enumerate(front)]
    ax.plot(xs, ys, "o-", color="#2858c8", label="front")
    if report["chosen"] is not None:
        c = front[report["chosen"]]["metrics"]
        ax.plot([c[objectives[0]]], [y_of(c, report["chosen"])], "o", ms=14, mfc="none",
                mec="#e68200", mew=2.5, label="chosen (knee)")
    base = report["base"]["metrics"]
    if len(objectives) > 1 and all(base.get(m) is not None for m in objectives[:2]):
        ax.plot([base[objectives[0]]], [base[objectives[1]]], "o", ms=14, mfc="none",
                mec="#00964a", mew=2.5, label="as written")
    ax.set_xlabel(f"{objectives[0]} [{units[objectives[0]]}] ({senses[objectives[0]]})")
    if len(objectives) > 1:
        ax.set_ylabel(f"{objectives[1]} [{units[objectives[1]]}] ({senses[objectives[1]]})")
    hv = report["hypervolume"]
    ax.set_title(f"{report['model']} on {report['scenario']}: {report['evaluations']} designs"
                 + (f", hypervolume {hv:.4g}" if hv is not None else ""))
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    plt.close(fig)


def run(study: Path, scheduler: Optional[str] = None, workers: int = 2,
        out: Path = Path("codesign-out"), check: bool = False, quiet: bool = False) -> dict[str, Any]:
    """The study's search on a cluster; writes front.csv and front.png into ``out``."""
    from dask.distributed import Client, LocalCluster

    cluster = None
    if scheduler:
        client = Client(scheduler)
    else:
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=None)
        client = Client(cluster)
    try:
        t0 = time.perf_counter()
        report = pickarm.optimize(study, client=client)
        elapsed = time.perf_counter() - t0
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    out.mkdir(parents=True, exist_ok=True)
    front_table(report).to_csv(out / "front.csv", index=False)
    plot_front(report, out / "front.png")
    same = pickarm.optimize(study) == report if check else None
    if not quiet:
        where = f"the cluster at {scheduler}" if scheduler else f"{workers} local workers"
        print(f"{report['evaluations']} designs ({report['infeasible']} infeasible) "
              f"in {elapsed:.1f} s on {where}")
        print(front_table(report).to_string(index=False))
        if same is not None:
            print("the same front as the local run:", same)
        print(f"wrote {out / 'front.csv'} and {out / 'front.png'}")
    return report


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("study", nargs="?", type=Path, default=DEFAULT_STUDY,
                    help="a scenario study file (default: the apple-wall example)")
    ap.add_argument("--scheduler", help="dask scheduler address (default: a LocalCluster)")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster workers (default 2)")
    ap.add_argument("--out", type=Path, default=Path("codesign-out"), help="output folder")
    ap.add_argument("--check", action="store_true", help="also run here and compare the fronts")
    a = ap.parse_args()
    run(a.study, a.scheduler, a.workers, a.out, a.check)


if __name__ == "__main__":
    main()
