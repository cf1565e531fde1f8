"""Scenario studies from Python: the same report as the CLI, the same front on a Dask
LocalCluster, designs and variants that agree with ``pick``, and NSGA-II against
pymoo's at the same budget (the hypervolume of each archive by pymoo's own indicator).

Run by crates/pickarm-py/ci.sh (PICKARM_BIN: the release CLI).
"""
from __future__ import annotations

import math
import sys
from pathlib import Path

import numpy as np
import pytest

import pickarm
from test_pickarm import ROOT, cli, same

EXAMPLES = ROOT / "crates" / "pickarm-core" / "models" / "examples"


def small_study(tmp_path: Path, population: int = 8, generations: int = 3) -> Path:
    """The apple-wall example study with a small search, beside the example's files."""
    text = (EXAMPLES / "apple_wall_study.toml").read_text()
    text = text.replace("population = 40", f"population = {population}")
    text = text.replace("generations = 25", f"generations = {generations}")
    text = text.replace('scenario = "apple_wall.toml"', f'scenario = "{EXAMPLES / "apple_wall.toml"}"')
    path = tmp_path / "study.toml"
    path.write_text(text)
    return path


def test_optimize_a_scenario_study_matches_the_cli(tmp_path):
    study = small_study(tmp_path)
    report, _ = cli("optimize", str(study), "--json")
    got = pickarm.optimize(study)
    same(got, report)
    assert got["method"] == "nsga2" and got["evaluations"] <= 8 * 4
    assert got["pareto"] and got["chosen"] is not None
    assert [o["metric"] for o in got["objectives"]] == ["fruit_per_hour", "reach_sum"]


def test_study_evaluate_and_variant_agree_with_pick(tmp_path):
    s = pickarm.Study(small_study(tmp_path))
    assert [v["name"] for v in s.variables] == [
        "upper_arm", "forearm", "deck_height", "wall_distance", "speed_scale"]
    assert s.metrics == ["fruit_per_hour", "harvest_rate", "reach_sum"]
    written = s.evaluate(s.written)
    p = pickarm.pick(EXAMPLES / "apple_wall.toml")
    assert written["metrics"]["fruit_per_hour"] == p["fruit_per_hour"]
    design = [0.45, 0.5, 0.6, 0.62, 1.25]
    scored = s.evaluate(design)
    model, task = s.variant(design)
    assert model.dof == 5 and task.fruits == 30
    np.testing.assert_allclose(model.fk(np.zeros(5))[:3, 3], [0.45 + 0.5 + 0.15, 0, 0.6], atol=1e-12)
    assert task.pick()["fruit_per_hour"] == scored["metrics"]["fruit_per_hour"]
    assert math.isclose(scored["metrics"]["reach_sum"], 0.95, rel_tol=1e-12)
    # Off the 10 mm step: snapped onto it.
    assert s.evaluate([0.4504, 0.5, 0.6, 0.62, 1.3])["variables"]["speed_scale"] == 1.25
    with pytest.raises(ValueError, match="one per variable"):
        s.evaluate([0.4, 0.5])
    with pytest.raises(ValueError, match="zone study"):
        pickarm.Study(ROOT / "crates" / "pickarm-core" / "models" / "eggplant_study.toml")
    with pytest.raises(ValueError, match="zone study"):
        pickarm.optimize("eggplant", client=object())


def test_an_infeasible_design_is_a_result_with_its_reason(tmp_path):
    s = pickarm.Study(small_study(tmp_path))
    # A short arm far from the wall picks less than half the apples.
    r = s.evaluate([0.4, 0.3, 0.0, 1.0, 1.0])
    assert r["feasible"] is False and r["violation"] > 0
    assert r["reason"].startswith("constraint not met: harvest_rate >= 0.5"), r["reason"]


def test_search_ask_tell_is_the_local_run(tmp_path):
    study = small_study(tmp_path)
    s = pickarm.Study(study)
    search = s.search()
    while (designs := search.ask()) is not None:
        search.tell([s._score(x) for x in reversed(designs)][::-1])
    assert search.report() == pickarm.optimize(study)
    with pytest.raises(ValueError, match="asked"):
        fresh = s.search()
        d = fresh.ask()
        fresh.tell([s._score(x) for x in reversed(d)])


@pytest.mark.cluster
def test_the_front_on_a_dask_local_cluster_is_the_local_front(tmp_path):
    from dask.distributed import Client, LocalCluster

    study = small_study(tmp_path)
    with LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                      dashboard_address=None) as cluster, Client(cluster) as client:
        on_cluster = pickarm.optimize(study, client=client)
        workers = len(client.scheduler_info()["workers"])
    assert workers == 2
    assert on_cluster == pickarm.optimize(study)


def test_nsga2_against_pymoo_at_the_same_budget(tmp_path):
    """pymoo's NSGA2 (same operators and parameters) on the same problem through
    ``Study.evaluate``: each archive's feasible front scored by pymoo's hypervolume
    indicator, against the study's reference point. pickarm's own hypervolume of its
    front equals pymoo's indicator on it."""
    pymoo = pytest.importorskip("pymoo")
    from pymoo.algorithms.moo.nsga2 import NSGA2
    from pymoo.core.problem import ElementwiseProblem
    from pymoo.indicators.hv import HV
    from pymoo.optimize import minimize

    population, generations = 12, 5
    study = small_study(tmp_path, population, generations)
    ours = pickarm.optimize(study)
    s = pickarm.Study(study)
    bounds = np.array([v["bounds"] for v in s.variables])
    archive = []

    class Wall(ElementwiseProblem):
        def __init__(self):
            super().__init__(n_var=len(bounds), n_obj=2, n_ieq_constr=1,
                             xl=bounds[:, 0], xu=bounds[:, 1])

        def _evaluate(self, x, out, *args, **kwargs):
            r = s.evaluate(list(map(float, x)))
            m = r["metrics"]
            f = [-(m["fruit_per_hour"] or 0.0), m["reach_sum"]]
            g = 0.5 - m["harvest_rate"] if m["harvest_rate"] is not None else 1.0
            archive.append((f, r["feasible"]))
            out["F"], out["G"] = f, [g]

    budget = ours["evaluations"]
    res = minimize(Wall(), NSGA2(pop_size=population), ("n_eval", budget), seed=1, verbose=False)
    assert len(archive) >= budget - population
    reference = np.array([-ours["reference_point"][0], ours["reference_point"][1]])
    hv = HV(ref_point=reference)
    theirs = np.array([f for f, ok in archive if ok])
    our_front = np.array([[-p["metrics"]["fruit_per_hour"], p["metrics"]["reach_sum"]]
                          for p in ours["pareto"] if p["feasible"]])
    ours_hv, theirs_hv = hv(our_front), hv(theirs)
    assert math.isclose(ours_hv, ours["hypervolume"], rel_tol=1e-9), (ours_hv, ours["hypervolume"])
    print(f"hypervolume at {budget} evaluations: pickarm {ours_hv:.3f}, pymoo {theirs_hv:.3f}",
          file=sys.stderr)
    assert ours_hv >= 0.95 * theirs_hv, (ours_hv, theirs_hv)
    assert res is not None
