"""Dispersion studies on a Dask ``distributed`` cluster give the local executor's results."""

from __future__ import annotations

import importlib.util

import numpy as np
import pytest

from symrv.montecarlo import MonteCarloConfig, run_montecarlo

# find_spec locates the package without importing it (a second of collection time)
pytestmark = pytest.mark.skipif(
    importlib.util.find_spec("distributed") is None, reason="needs dask.distributed"
)

STUDY = {
    "seed": 2024,
    "samples": 16,
    "chunk_size": 3,
    "vehicle": {"name": "rvrtv", "z_cg": "1.27 mm"},
    "initial": {
        "altitude": "180000 ft",
        "velocity": "21600 ft/s",
        "flight_path_angle": "-20.6 deg",
        "p": "3 turn/s",
    },
    "simulation": {"t_end": "10 s", "mode": "straight", "n_out": 101},
    "lock_in": {"dwell": "2 s"},
    "dispersions": {
        "principal_axis_tilt_xz": {"distribution": "normal", "mean": 0.0, "sd": "0.6 deg"},
        "beta": {"distribution": "uniform", "low": "-1 deg", "high": "1 deg"},
    },
}


@pytest.fixture(scope="module")
def config():
    return MonteCarloConfig.from_mapping(STUDY, source="dask-study")


@pytest.fixture(scope="module")
def local(config):
    return run_montecarlo(config, executor="serial", progress=False)


def _same(a, b):
    assert a.statistics == b.statistics
    for key, column in a.samples.items():
        assert np.array_equal(column, b.samples[key], equal_nan=column.dtype.kind == "f"), key
    assert a.to_json() == b.to_json()


def test_cluster_at_a_scheduler_address_matches_the_local_executor(config, local, tmp_path):
    from distributed import LocalCluster

    with LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        result = run_montecarlo(
            config, scheduler=cluster.scheduler_address, out_dir=tmp_path, progress=False
        )
    assert result.chunks_computed == 6
    assert len(list((tmp_path / "chunks").glob("chunk-*.json"))) == 6
    assert 0 < result.statistics["lock_in"]["count"] < 16
    _same(result, local)


def test_local_cluster_started_for_the_run_matches_the_local_executor(config, local):
    result = run_montecarlo(config, executor="dask", workers=2, progress=False)
    _same(result, local)


def test_unreachable_scheduler_is_an_os_error(config):
    import dask

    with dask.config.set({"distributed.comm.timeouts.connect": "1s"}), pytest.raises(OSError):
        run_montecarlo(config, scheduler="tcp://127.0.0.1:9", progress=False)
