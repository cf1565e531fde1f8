"""Design sweep of a picking arm over a dask cluster: link lengths x pedestal height.

    python examples/python/sweep.py                       # 27 variants of the eggplant arm
    python examples/python/sweep.py --upper 0.3,0.4 --forearm 0.35 --pedestal 0.24,0.44
    python examples/python/sweep.py --model my_arm.toml --links upper,fore --out runs/a
    python examples/python/sweep.py --scheduler tcp://10.0.0.5:8786   # a real cluster

Every variant is the base model file (the built-in ``eggplant`` arm, or a TOML model)
with the D-H length ``a`` of two links (``--links``, default ``shoulder,elbow``: the
upper arm and the forearm) and the pedestal (the z of ``[robot] base``) replaced. A dask
worker writes the variant and a small picking scenario into its own temporary folder
and scores it with pickarm:

* ``coverage``: the fraction of the crop's required zone (``--zone``, default the
  built-in ``eggplant`` zone) reached with its approach inside the joint limits;
* ``volume`` (m^3), ``section_area`` (m^2), ``reach`` (m): the sampled workspace;
* ``mean_cycle_time`` (s per fruit), ``picked`` of ``fruits``: a picking task on a
  short generated greenhouse row of eggplant (3 plants, one platform stop).

All lengths are SI (m) on the command line and in the table. The cluster is
``--scheduler ADDRESS``, or by default a ``LocalCluster(n_workers=2,
threads_per_worker=1)``. Writes ``sweep.csv`` (a pandas table, one row per variant,
ranked) and ``sweep.png`` (each metric over upper arm x forearm, one column per
pedestal height) into ``--out`` (default ``sweep-out``). The default sweep runs in well
under a minute on two cores.
"""
from __future__ import annotations

import argparse
import itertools
import math
import os
import re
import sys
import tempfile
import time
from pathlib import Path
from typing import Any, Optional, Sequence

import pickarm

# The picking task every variant is timed on: the eggplant row of
# models/eggplant_row.toml, shortened to 3 plants and one platform stop. `{model}` is
# the variant's file name (relative to the scenario). Units mm and deg.
SCENARIO = """\
name = "sweep-row"
model = "{model}"
order = "optimized"
seed = 7

[units]
length = "mm"
angle = "deg"

[fruits]
radius = 35
[fruits.row]
y = 550
x = [-400, 400]
spacing = 400
stem_height = 1100
stem_radius = 8
fruits_per_plant = [1, 4]
height = [200, 900]
offset = [40, 100]

[approach]
direction = "radial"
pre_grasp = 80
speed = 200
acceleration = 1000
tolerance = 0

[times]
detect = 0.2
grip = 0.5
detach = 1.0
release = 0.3

[home]
joints = {home}

[drop]
joints = {drop}
every = 1

[obstacles]
floor = 0
stems = true
link_radius = 30
gripper_clearance = 60
"""

# Home and bin configurations of the eggplant row (deg), for a 4-joint arm; other arms
# get them cut or padded with zeros to their joint count unless --home / --drop are
# given.
HOME = [0, 90, -150, 60]
DROP = [-90, 60, -120, 60]

METRICS = [
    ("coverage", "zone coverage", "{:.0%}"),
    ("volume", "workspace volume [m^3]", "{:.3f}"),
    ("mean_cycle_time", "cycle time [s/fruit]", "{:.2f}"),
]

_NUMBER = r"[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def model_text(model: str) -> str:
    """The TOML text of a built-in model name or a model file."""
    if model in pickarm.BUILTIN_MODELS:
        return pickarm.builtin_source(model)
    return Path(model).read_text(encoding="utf-8")


def length_scale(text: str) -> float:
    """File units per metre: 1000 for `length = "mm"`, 1 for "m"."""
    m = re.search(r'^\s*length\s*=\s*"(mm|m)"', text, re.MULTILINE)
    if not m:
        raise ValueError('the model file has no [units] length = "mm" or "m"')
    return 1000.0 if m.group(1) == "mm" else 1.0


def _fmt(x: float) -> str:
    return repr(float(x))


def variant_toml(text: str, lengths: dict[str, float], pedestal: float) -> str:
    """`text` with each named link's D-H `a` and the base's z replaced (values in m),
    without its [mechanism] and [simulation] sections: their parts and markers are
    placed for the original lengths, so the variant's mechanism is generated from its
    chain instead (pickarm does that for a model without one)."""
    scale = length_scale(text)
    out: list[str] = []
    table = ""
    link_name: Optional[str] = None
    pending: list[str] = []  # the current [[robot.links]] block
    seen: set[str] = set()
    base_done = False

    def flush() -> None:
        nonlocal pending, link_name
        if link_name is not None and link_name in lengths:
            value = _fmt(lengths[link_name] * scale)
            block = "\n".join(pending)
            block, n = re.subn(rf"^(\s*a\s*=\s*){_NUMBER}", lambda m: m.group(1) + value,
                               block, count=1, flags=re.MULTILINE)
            if n == 0:  # no `a` line: a defaults to 0, add one
                block += f"\na = {value}"
            pending = block.split("\n")
            seen.add(link_name)
        out.extend(pending)
        pending, link_name = [], None

    for line in text.splitlines():
        header = re.match(r"^\s*\[\[?\s*([A-Za-z0-9_.]+)\s*\]\]?", line)
        if header:
            flush()
            table = header.group(1)
        if table.startswith(("mechanism", "simulation")):
            continue
        if table == "robot.links":
            pending.append(line)
            m = re.match(r'^\s*name\s*=\s*"([^"]*)"', line)
            if m:
                link_name = m.group(1)
            continue
        if table == "robot" and re.match(r"^\s*base\s*=", line):
            m = re.match(rf"^(\s*base\s*=\s*\{{\s*translation\s*=\s*\[\s*{_NUMBER}\s*,\s*"
                         rf"{_NUMBER}\s*,\s*)({_NUMBER})(.*)$", line)
            if not m:
                raise ValueError("expected `base = { translation = [x, y, z], ... }` "
                                 "in [robot]")
            line = m.group(1) + _fmt(pedestal * scale) + m.group(3)
            base_done = True
        out.append(line)
    flush()
    missing = set(lengths) - seen
    if missing:
        raise ValueError(f"no [[robot.links]] named {sorted(missing)}")
    if not base_done:
        raise ValueError("the model file has no `base = { translation = [...] }` in "
                         "[robot]")
    return "\n".join(out) + "\n"


def fit(joints: Sequence[float], dof: int) -> list[float]:
    """`joints` cut or padded with zeros to `dof` values."""
    return (list(joints) + [0.0] * dof)[:dof]


def evaluate(variant: dict[str, float], base_text: str, links: Sequence[str], zone: str,
             samples: int, home: Optional[Sequence[float]] = None,
             drop: Optional[Sequence[float]] = None) -> dict[str, Any]:
    """Scores one variant (runs on a dask worker, in a temporary folder of its own)."""
    start = time.perf_counter()
    row: dict[str, Any] = dict(variant)
    lengths = {links[0]: variant["upper"], links[1]: variant["forearm"]}
    try:
        with tempfile.TemporaryDirectory(prefix="pickarm-sweep-") as tmp:
            arm = Path(tmp) / "arm.toml"
            arm.write_text(variant_toml(base_text, lengths, variant["pedestal"]),
                           encoding="utf-8")
            m = pickarm.Model(str(arm))
            # The variant is what was asked for: read the D-H rows back.
            dh = m.info()["dh"]
            names = m.joint_names
            for link, value in lengths.items():
                got = dh["rows"][names.index(link)]["a"]
                assert abs(got - value) < 1e-9, (link, got, value)
            assert abs(dh["base"]["translation"][2] - variant["pedestal"]) < 1e-9
            row["coverage"] = m.coverage(zone)["fraction"]
            ws = m.workspace(samples=samples)
            row["volume"] = ws["volume"]
            row["section_area"] = ws["section_area"]
            row["reach"] = ws["reach"]
            scenario = Path(tmp) / "scenario.toml"
            scenario.write_text(SCENARIO.format(
                model=arm.name, home=list(home) if home else fit(HOME, m.dof),
                drop=list(drop) if drop else fit(DROP, m.dof)), encoding="utf-8")
            p = pickarm.pick(str(scenario))
            row["fruits"] = p["fruits"]
            row["picked"] = p["picked"]
            mean = p["mean_cycle_time"]
            row["mean_cycle_time"] = math.nan if mean is None else mean
            row["total_time"] = p["total_time"]
            row["error"] = ""
    except (pickarm.PickarmError, ValueError, AssertionError) as e:
        row["error"] = f"{type(e).__name__}: {e}"
    row["seconds"] = time.perf_counter() - start
    return row


def rank(df):
    """Best first: full coverage, most fruit picked, then the shortest cycle time, then
    the smallest workspace volume (the smaller arm)."""
    keys = ["coverage", "picked", "mean_cycle_time", "volume"]
    for k in keys:
        if k not in df:
            df[k] = math.nan
    df = df.sort_values(keys, ascending=[False, False, True, True], na_position="last")
    df.insert(0, "rank", range(1, len(df) + 1))
    return df.reset_index(drop=True)


def figure(df, path: Path) -> None:
    """Each metric (rows) over upper arm x forearm (cells), one column per pedestal."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    import numpy as np

    uppers = sorted(df["upper"].unique())
    fores = sorted(df["forearm"].unique())
    peds = sorted(df["pedestal"].unique())
    fig, axes = plt.subplots(len(METRICS), len(peds), squeeze=False,
                             figsize=(3.2 * len(peds) + 1.2, 2.8 * len(METRICS)),
                             constrained_layout=True)
    for r, (key, label, fmt) in enumerate(METRICS):
        values = df[key].astype(float).to_numpy() if key in df else np.array([np.nan])
        finite = values[np.isfinite(values)]
        lo, hi = (finite.min(), finite.max()) if finite.size else (0.0, 1.0)
        for c, ped in enumerate(peds):
            ax = axes[r][c]
            grid = np.full((len(fores), len(uppers)), np.nan)
            for _, row in df[df["pedestal"] == ped].iterrows():
                if key in row:
                    grid[fores.index(row["forearm"]), uppers.index(row["upper"])] = row[key]
            cmap = "viridis_r" if key == "mean_cycle_time" else "viridis"
            im = ax.imshow(grid, origin="lower", cmap=cmap, vmin=lo, vmax=hi,
                           aspect="auto")
            for (i, j), v in np.ndenumerate(grid):
                r_, g_, b_, _ = im.cmap(im.norm(v)) if np.isfinite(v) else (0, 0, 0, 1)
                dark = 0.299 * r_ + 0.587 * g_ + 0.114 * b_ < 0.5
                ax.text(j, i, "-" if np.isnan(v) else fmt.format(v), ha="center",
                        va="center", fontsize=8, color="white" if dark else "black")
            ax.set_xticks(range(len(uppers)), [f"{u:.2f}" for u in uppers])
            ax.set_yticks(range(len(fores)), [f"{f:.2f}" for f in fores])
            if r == len(METRICS) - 1:
                ax.set_xlabel("upper arm [m]")
            if c == 0:
                ax.set_ylabel(f"{label}\nforearm [m]")
            if r == 0:
                ax.set_title(f"pedestal {ped:.2f} m")
        fig.colorbar(im, ax=axes[r].tolist(), shrink=0.9, label=label)
    best = df.iloc[0]
    fig.suptitle(f"{len(df)} variants; best: upper {best['upper']:.2f} m, forearm "
                 f"{best['forearm']:.2f} m, pedestal {best['pedestal']:.2f} m")
    fig.savefig(path, dpi=120)
    plt.close(fig)


def run_sweep(upper: Sequence[float], forearm: Sequence[float], pedestal: Sequence[float],
              *, model: str = "eggplant", links: Sequence[str] = ("shoulder", "elbow"),
              zone: str = "eggplant", samples: int = 1_000_000,
              scheduler: Optional[str] = None, workers: int = 2,
              home: Optional[Sequence[float]] = None, drop: Optional[Sequence[float]] = None,
              out: str | os.PathLike[str] = "sweep-out", quiet: bool = False):
    """Runs the sweep on a dask cluster; returns the ranked pandas table and writes
    `out/sweep.csv` and `out/sweep.png`."""
    import pandas as pd
    from dask.distributed import Client, LocalCluster

    if len(links) != 2:
        raise ValueError("links: give two link names (upper arm, forearm)")
    base_text = model_text(model)
    variant_toml(base_text, {links[0]: 1.0, links[1]: 1.0}, 1.0)  # fails early if unusable
    variants = [dict(upper=float(u), forearm=float(f), pedestal=float(p))
                for u, f, p in itertools.product(upper, forearm, pedestal)]
    started = time.perf_counter()
    if scheduler:
        cluster = None
        client = Client(scheduler)
    else:
        # One pickarm thread per worker process: the workers share the cores.
        os.environ.setdefault("RAYON_NUM_THREADS", "1")
        cluster = LocalCluster(n_workers=workers, threads_per_worker=1, processes=True,
                               dashboard_address=":0")
        client = Client(cluster)
    try:
        if __name__ != "__main__" and Path(__file__).stem == __name__:
            # Imported (not run as a script, whose functions dask sends by value): the
            # workers import this file too, so send it to them.
            client.upload_file(__file__)
        futures = client.map(evaluate, variants, base_text=base_text, links=list(links),
                             zone=zone, samples=samples, home=home, drop=drop, pure=False)
        rows = client.gather(futures)
        n_workers = len(client.scheduler_info()["workers"])
    finally:
        client.close()
        if cluster is not None:
            cluster.close()
    df = rank(pd.DataFrame(rows))
    df.attrs["workers"] = n_workers
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    df.to_csv(out / "sweep.csv", index=False)
    figure(df, out / "sweep.png")
    if not quiet:
        with pd.option_context("display.width", 160, "display.max_columns", 20):
            shown = df if df["error"].any() else df.drop(columns=["error"])
            print(shown.to_string(index=False, float_format=lambda x: f"{x:.4g}"))
        print(f"{len(df)} variants on {n_workers} workers in "
              f"{time.perf_counter() - started:.1f} s; wrote {out / 'sweep.csv'}, "
              f"{out / 'sweep.png'}")
    return df


def _lengths(text: str) -> list[float]:
    try:
        values = [float(x) for x in text.split(",") if x.strip()]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated metres, got {text!r}")
    if not values or any(not (v > 0 and math.isfinite(v)) for v in values):
        raise argparse.ArgumentTypeError(f"expected positive lengths in m, got {text!r}")
    return values


def _angles(text: str) -> list[float]:
    try:
        values = [float(x) for x in text.split(",")]
    except ValueError:
        raise argparse.ArgumentTypeError(f"expected comma-separated degrees, got {text!r}")
    if not all(math.isfinite(v) for v in values):
        raise argparse.ArgumentTypeError(f"expected finite degrees, got {text!r}")
    return values


def main(argv: Optional[Sequence[str]] = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", default="eggplant",
                    help="built-in model name or a TOML model file (default eggplant)")
    ap.add_argument("--links", default="shoulder,elbow",
                    help="the two links whose D-H `a` is swept (default shoulder,elbow)")
    ap.add_argument("--upper", type=_lengths, default=[0.30, 0.35, 0.40],
                    help="upper-arm lengths, m (default 0.30,0.35,0.40)")
    ap.add_argument("--forearm", type=_lengths, default=[0.30, 0.35, 0.40],
                    help="forearm lengths, m (default 0.30,0.35,0.40)")
    ap.add_argument("--pedestal", type=_lengths, default=[0.24, 0.34, 0.44],
                    help="pedestal heights (base z), m (default 0.24,0.34,0.44)")
    ap.add_argument("--zone", default="eggplant",
                    help="required zone: built-in name or zone file (default eggplant)")
    ap.add_argument("--samples", type=int, default=1_000_000,
                    help="workspace samples per variant (default 1000000)")
    ap.add_argument("--home", type=_angles, metavar="DEG,...",
                    help="home joints of the picking task, deg (default 0,90,-150,60)")
    ap.add_argument("--drop", type=_angles, metavar="DEG,...",
                    help="bin joints of the picking task, deg (default -90,60,-120,60)")
    ap.add_argument("--scheduler", metavar="ADDRESS",
                    help="dask scheduler address (default: a 2-worker LocalCluster)")
    ap.add_argument("--workers", type=int, default=2,
                    help="LocalCluster workers when no --scheduler (default 2)")
    ap.add_argument("--out", default="sweep-out", help="output folder (default sweep-out)")
    args = ap.parse_args(argv)
    links = [s.strip() for s in args.links.split(",")]
    if len(links) != 2:
        ap.error("--links: give two link names, e.g. shoulder,elbow")
    zone = args.zone
    if zone not in pickarm.BUILTIN_ZONES:
        zone = str(Path(zone).resolve())  # workers have their own working directory
    run_sweep(args.upper, args.forearm, args.pedestal, model=args.model, links=links,
              zone=zone, samples=args.samples, scheduler=args.scheduler,
              workers=args.workers, home=args.home, drop=args.drop, out=args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
