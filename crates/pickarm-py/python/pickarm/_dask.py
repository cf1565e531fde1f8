"""A scenario study's search with each generation scored on a Dask cluster.

The search (NSGA-II, seeded) runs in this process as ask / tell; every generation's new
designs are mapped over the cluster, one task per design, and each worker loads the
study (its task and arm) once per process. The scores come back in the order asked,
so the front is the one ``optimize(study)`` finds here, bit for bit.
"""
from __future__ import annotations

import os
from typing import Any

from ._pickarm import Study

_LOADED: dict[str, Study] = {}


def _score(path: str, values: list[float]) -> tuple:
    """One design scored on a worker (the study loaded once per worker process)."""
    study = _LOADED.get(path)
    if study is None:
        study = _LOADED[path] = Study(path)
    return study._score(values)


def optimize_on(study: Any, client: Any) -> dict[str, Any]:
    """``study``'s search with the designs scored by ``client``'s workers."""
    path = os.fspath(study)
    if os.path.exists(path):
        path = os.path.abspath(path)  # the workers' working folders may differ
    search = Study(path).search()
    while True:
        designs = search.ask()
        if designs is None:
            break
        futures = client.map(_score, [path] * len(designs), designs, pure=False)
        search.tell(client.gather(futures))
    return search.report()
