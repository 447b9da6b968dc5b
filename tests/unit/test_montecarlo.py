"""Dispersion studies: configuration, draws, lock-in detection, executors, resume."""

from __future__ import annotations

import copy
import json
import math
import os
import re
import shutil
import signal
import time
import warnings
from importlib import resources

import numpy as np
import pytest

from symrv import ConfigError
from symrv import montecarlo as mc
from symrv.montecarlo import (
    Dispersion,
    LockInCriterion,
    MonteCarloConfig,
    detect_lock_in,
    run_montecarlo,
    trajectory_metrics,
)
from symrv.montecarlo import result as mc_result
from symrv.montecarlo import run as mc_run

# A short, cheap study: the RVRTV with Hodapp & Clark's c.g. offset, straight
# entry for 10 s (through roll resonance near 5 s), principal-axis tilts wide
# enough that some samples lock in.
STUDY = {
    "title": "test study",
    "seed": 7,
    "samples": 24,
    "chunk_size": 5,
    "vehicle": {"name": "rvrtv", "z_cg": "1.27 mm"},
    "initial": {
        "altitude": 54864.0,
        "velocity": 6583.68,
        "flight_path_angle": "-20.6 deg",
        "p": "3 turn/s",
    },
    "simulation": {"t_end": "10 s", "mode": "straight", "n_out": 101},
    "lock_in": {"band": 0.1, "dwell": "2 s"},
    "dispersions": {
        "principal_axis_tilt_xz": {"distribution": "normal", "mean": "0 deg", "sd": "0.6 deg"},
        "Cm0": {"distribution": "uniform", "low": -1e-4, "high": 1e-4},
        "alpha": {"distribution": "fixed", "value": "0.5 deg"},
    },
}


def study(**changes):
    data = copy.deepcopy(STUDY)
    for key, value in changes.items():
        if isinstance(value, dict) and isinstance(data.get(key), dict):
            data[key].update(value)
        else:
            data[key] = value
    return MonteCarloConfig.from_mapping(data, source="study.toml")


def same_table(a, b):
    assert a.keys() == b.keys()
    for k in a:
        if a[k].dtype.kind == "f":
            assert np.array_equal(a[k], b[k], equal_nan=True), k
        else:
            assert np.array_equal(a[k], b[k]), k


# ------------------------------------------------------------------ lock-in


def _reference_lock_in(t, lam, band, dwell):
    """Brute force over all index pairs, straight from the definition."""
    best, start = 0.0, math.nan
    n = len(t)
    for i in range(n):
        for j in range(i, n):
            ok = all(
                math.isfinite(lam[k]) and abs(abs(lam[k]) - 1.0) <= band for k in range(i, j + 1)
            )
            if not ok:
                break
            if math.isnan(start) or t[j] - t[i] > best:  # the first longest stay
                best, start = t[j] - t[i], t[i]
    return not math.isnan(start) and best >= dwell * (1 - 1e-9), best, start


def test_lock_in_constant_ratio_is_locked_for_either_spin_direction():
    t = np.linspace(0.0, 10.0, 101)
    for sign in (1.0, -1.0):
        lock = detect_lock_in(t, np.full(t.size, 1.02 * sign), band=0.05, dwell=3.0)
        assert lock.locked and lock.duration == pytest.approx(10.0)
        assert (lock.start, lock.end) == (0.0, 10.0)


def test_lock_in_passage_through_resonance_is_not_lock_in():
    # λ falls linearly 2 → 0 over 20 s: in the ±0.1 band for 2 s
    t = np.linspace(0.0, 20.0, 2001)
    lam = 2.0 - 0.1 * t
    lock = detect_lock_in(t, lam, band=0.1, dwell=3.0)
    assert not lock.locked
    assert lock.duration == pytest.approx(2.0, abs=0.021)  # grid points at the edges
    assert lock.start == pytest.approx(9.0, abs=0.011)
    assert detect_lock_in(t, lam, band=0.1, dwell=1.9).locked


def test_lock_in_nan_and_excursions_end_a_stay():
    t = np.linspace(0.0, 10.0, 11)
    lam = np.ones(11)
    lam[5] = np.nan  # statically unstable moment: p_cr undefined
    lock = detect_lock_in(t, lam, band=0.1, dwell=5.0)
    assert not lock.locked and lock.duration == pytest.approx(4.0)
    lam[5] = 1.5
    assert detect_lock_in(t, lam, band=0.1, dwell=4.0).locked
    never = detect_lock_in(t, np.full(11, 3.0))
    assert not never.locked and never.duration == 0.0 and math.isnan(never.start)


def test_lock_in_dwell_exactly_met_on_a_rounded_grid():
    t = np.linspace(0.0, 1.0, 11) * 3.0  # t[10] - t[0] may round either way
    assert detect_lock_in(t, np.ones(11), band=0.1, dwell=3.0).locked
    assert not detect_lock_in(t, np.ones(11), band=0.1, dwell=3.0001).locked


def test_lock_in_matches_the_definition_on_random_histories():
    rng = np.random.default_rng(3)
    for _ in range(200):
        n = int(rng.integers(1, 30))
        t = np.cumsum(rng.uniform(0.05, 1.0, n))
        lam = rng.choice([0.95, 1.0, 1.08, -1.02, 1.3, 0.5, np.nan], n)
        band, dwell = 0.1, float(rng.uniform(0.1, 4.0))
        lock = detect_lock_in(t, lam, band, dwell)
        locked, duration, start = _reference_lock_in(list(t), list(lam), band, dwell)
        assert lock.locked == locked
        assert lock.duration == pytest.approx(duration)
        if not math.isnan(start):
            assert lock.start == start


def test_lock_in_rejects_bad_arguments():
    with pytest.raises(ValueError, match="band"):
        detect_lock_in([0, 1], [1, 1], band=0.0)
    with pytest.raises(ValueError, match="dwell"):
        detect_lock_in([0, 1], [1, 1], dwell=-1.0)
    with pytest.raises(ValueError, match="shapes"):
        detect_lock_in([0, 1, 2], [1, 1])


def test_lock_in_of_a_physical_case():
    """RVRTV, z_cg/d = 0.00333: alone it passes resonance; with a 0.57° tilt it locks in."""
    from symrv import load_vehicle
    from symrv.simulate import InitialState, six_dof

    v = load_vehicle("rvrtv")
    init = InitialState(
        altitude=54864.0,
        velocity=6583.68,
        flight_path_angle=math.radians(-20.6),
        alpha=0.01,
        p=18.85,
    )
    offset = v.replace(z_cg=0.00333 * v.d)
    kw = {"mode": "straight", "rtol": 1e-8, "atol": 1e-8, "n_out": 201}
    passing = trajectory_metrics(six_dof(offset, init, 20.0, **kw))
    tilted = offset.replace(Jxz=0.01 * (v.Iz - v.Ix))
    captured = trajectory_metrics(six_dof(tilted, init, 20.0, **kw))
    assert not passing["locked_in"] and passing["lock_in_duration"] < 1.5
    assert passing["roll_rate_excursion"] < 1.0
    assert captured["locked_in"] and captured["lock_in_duration"] > 8.0
    assert captured["roll_rate_excursion"] > 50.0  # spun up with the pitch frequency
    assert math.degrees(captured["peak_total_alpha"]) > 5.0


# ------------------------------------------------------------------- config


def test_example_file_is_package_data_and_loads():
    path = resources.files("symrv") / "examples" / "montecarlo_rvrtv.toml"
    with resources.as_file(path) as p:
        cfg = MonteCarloConfig.from_toml(p)
    assert cfg.vehicle.name == "rvrtv" and cfg.samples == 1000
    assert cfg.initial.p == pytest.approx(6 * math.pi)
    assert cfg.initial.altitude == pytest.approx(54864.0)
    by = {d.parameter: d for d in cfg.dispersions}
    assert by["z_cg"].parameters == {"mean": 0.0, "sd": pytest.approx(6e-4)}
    assert by["p"].parameters["high"] == pytest.approx(3.3 * 2 * math.pi)
    assert cfg.lock_in == LockInCriterion(0.1, 3.0)


def test_config_values_and_nominal_changes():
    cfg = study()
    assert cfg.vehicle.z_cg == pytest.approx(1.27e-3)
    assert cfg.initial.flight_path_angle == pytest.approx(math.radians(-20.6))
    assert cfg.simulation.t_end == 10.0 and cfg.simulation.mode == "straight"
    assert cfg.lock_in.dwell == 2.0
    assert cfg.parameter_names == ("Cm0", "alpha", "principal_axis_tilt_xz")


def _write(tmp_path, text):
    path = tmp_path / "bad.toml"
    path.write_text(
        'seed = 1\nsamples = 4\n[vehicle]\nname = "rvrtv"\n'
        "[initial]\naltitude = 54864.0\nvelocity = 6583.68\n"
        '[simulation]\nt_end = 1.0\nmode = "frozen"\n' + text,
        encoding="utf-8",
    )
    return path


@pytest.mark.parametrize(
    ("text", "key", "value", "expected"),
    [
        (
            'z_cg = { distribution = "normal", mean = 0.0, sd = "-0.5 mm" }',
            "dispersions.z_cg.sd",
            "-0.5 mm",
            "standard deviation ≥ 0",
        ),
        (
            'Cm0 = { distribution = "uniform", low = 1e-3, high = -1e-3 }',
            "dispersions.Cm0.high",
            -1e-3,
            "upper bound ≥ low",
        ),
        (
            'z_cg = { distribution = "gaussian", mean = 0.0, sd = 1e-3 }',
            "dispersions.z_cg.distribution",
            "gaussian",
            "'normal', 'uniform', 'fixed'",
        ),
        (
            'z_cg = { distribution = "normal", mean = 0.0, sigma = 1e-3 }',
            "dispersions.z_cg.sigma",
            1e-3,
            "distribution, mean, sd",
        ),
        (
            'zcg = { distribution = "fixed", value = 0.0 }',
            "dispersions.zcg",
            None,
            "did you mean 'z_cg'?",
        ),
        (
            'z_cg = { distribution = "normal", mean = nan, sd = 1e-3 }',
            "dispersions.z_cg.mean",
            math.nan,
            "finite",
        ),
        (
            'z_cg = { distribution = "normal", mean = 0.0, sd = "0.5 kg" }',
            "dispersions.z_cg.sd",
            "0.5 kg",
            "a length",
        ),
        (
            'p = { distribution = "fixed", value = "3 Hz" }',
            "dispersions.p.value",
            "3 Hz",
            "angle per time",
        ),
        (
            'Jxz = { distribution = "fixed", value = 0.0 }\n'
            'principal_axis_tilt_xz = { distribution = "fixed", value = 0.0 }',
            "dispersions.principal_axis_tilt_xz",
            None,
            "not both",
        ),
    ],
)
def test_config_errors_name_file_key_value(tmp_path, monkeypatch, text, key, value, expected):
    import symrv.simulate

    def no_integration(*args, **kwargs):
        raise AssertionError("integrated before the configuration was checked")

    monkeypatch.setattr(symrv.simulate, "six_dof", no_integration)
    path = _write(tmp_path, "[dispersions]\n" + text + "\n")
    with pytest.raises(ConfigError) as info:
        run_montecarlo(path, executor="serial", progress=False)
    err = info.value
    assert err.path == str(path) and err.key == key
    if value is not None:
        if isinstance(value, float) and math.isnan(value):
            assert math.isnan(err.value)
        else:
            assert err.value == value
    message = str(err)
    assert str(path) in message and key in message and expected in message


@pytest.mark.parametrize(
    ("text", "key"),
    [
        ("sede = 3\n", "sede"),
        ("[lock_in]\nband = 1.5\n", "lock_in.band"),
        ("[lock_in]\ndwel = 1.0\n", "lock_in.dwel"),
        ("[statistics]\nconfidence = 1.0\n", "statistics.confidence"),
    ],
)
def test_other_config_errors(tmp_path, text, key):
    path = _write(tmp_path, text)
    if not text.startswith("["):  # a top-level key goes before the tables
        path.write_text(text + path.read_text(), encoding="utf-8")
    with pytest.raises(ConfigError) as info:
        MonteCarloConfig.from_toml(path)
    assert info.value.key == key


def test_config_missing_file_and_bad_toml(tmp_path):
    with pytest.raises(ConfigError, match="existing TOML file"):
        MonteCarloConfig.from_toml(tmp_path / "missing.toml")
    bad = tmp_path / "syntax.toml"
    bad.write_text("seed = = 1\n", encoding="utf-8")
    with pytest.raises(ConfigError, match="valid TOML"):
        MonteCarloConfig.from_toml(bad)
    with pytest.raises(ConfigError) as info:
        MonteCarloConfig.from_mapping({**STUDY, "vehicle": {"name": "rvrvt"}}, source="s.toml")
    assert info.value.key == "vehicle.name" and "did you mean 'rvrtv'" in str(info.value)


# -------------------------------------------------------------------- draws


def test_draws_depend_only_on_seed_parameter_and_distribution():
    a = study().draw()
    assert all(v.shape == (24,) for v in a.values())
    same = study().draw()
    assert all(np.array_equal(a[k], same[k]) for k in a)
    other = study(seed=8).draw()
    assert not np.array_equal(a["Cm0"], other["Cm0"])
    # another dispersion (and another file order) leaves the existing draws unchanged
    extra = dict(STUDY["dispersions"])
    extra = {"Cn0": {"distribution": "normal", "mean": 0.0, "sd": 1e-4}, **extra}
    more = study(dispersions=extra).draw()
    assert all(np.array_equal(a[k], more[k]) for k in a)
    assert np.all(a["alpha"] == math.radians(0.5))
    assert np.all((-1e-4 <= a["Cm0"]) & (a["Cm0"] < 1e-4))


def test_draws_follow_their_distributions():
    normal = Dispersion("z_cg", "normal", (1e-3, 2e-4)).draw(11, 20000)
    assert normal.mean() == pytest.approx(1e-3, abs=3 * 2e-4 / math.sqrt(20000) * 2)
    assert normal.std() == pytest.approx(2e-4, rel=0.03)
    uniform = Dispersion("Cm0", "uniform", (-1.0, 3.0)).draw(11, 20000)
    assert uniform.min() >= -1.0 and uniform.max() < 3.0
    assert uniform.mean() == pytest.approx(1.0, abs=0.05)
    with pytest.raises(ValueError, match="sd"):
        Dispersion("z_cg", "normal", (0.0, -1.0))


def test_principal_axis_tilt_is_the_exact_inclination():
    cfg = study()
    for eps in (math.radians(0.5), math.radians(-3.0), math.radians(5.0)):
        vehicle, _ = cfg.sample_inputs({"principal_axis_tilt_xz": eps})
        vectors = np.linalg.eigh(vehicle.inertia_tensor)[1]
        axis = vectors[:, 0] * np.sign(vectors[0, 0])  # least moment: the roll axis
        assert math.atan2(axis[2], axis[0]) == pytest.approx(eps, abs=1e-12)
        assert (vehicle.Ix, vehicle.Iz) == (cfg.vehicle.Ix, cfg.vehicle.Iz)
    vehicle, _ = cfg.sample_inputs({"principal_axis_tilt_xy": 1e-3})
    axis = np.linalg.eigh(vehicle.inertia_tensor)[1][:, 0]
    axis = axis * np.sign(axis[0])
    assert math.atan2(axis[1], axis[0]) == pytest.approx(1e-3, rel=1e-9)
    # small angles: the model's inclination δ_β = Jxy/(Iy − Ix)
    assert vehicle.principal_axis_inclination.real == pytest.approx(1e-3, rel=1e-5)


# --------------------------------------------------------------- statistics


def test_clopper_pearson_interval():
    assert mc_result._interval(0, 10, 0.95) == [0.0, pytest.approx(1 - 0.025 ** (1 / 10))]
    assert mc_result._interval(10, 10, 0.95) == [pytest.approx(0.025 ** (1 / 10)), 1.0]
    low, high = mc_result._interval(5, 10, 0.95)
    assert (low, high) == (pytest.approx(0.187086, abs=1e-6), pytest.approx(0.812914, abs=1e-6))


# --------------------------------------------------------------------- runs


@pytest.fixture(scope="module")
def reference():
    return run_montecarlo(study(), executor="serial", progress=False)


def test_statistics_of_a_run(reference):
    s = reference.statistics
    assert s["samples"] == 24 and s["completed"] == 24 and s["failed"] == 0
    locked = reference.samples["locked_in"]
    assert s["lock_in"]["count"] == int(locked.sum())
    assert 0 < locked.sum() < 24  # the tilts put some samples in, some out
    assert s["lock_in"]["probability"] == locked.mean()
    assert s["lock_in"]["interval"] == mc_result._interval(int(locked.sum()), 24, 0.95)
    assert s["metrics"]["peak_total_alpha"]["max"] == reference.samples["peak_total_alpha"].max()
    # lock-in spins the vehicle up with the pitch frequency
    excursion = reference.samples["roll_rate_excursion"]
    assert excursion[locked].min() > excursion[~locked].max()
    assert s["terminations"]["t_end"] == 24
    doc = json.loads(reference.to_json(), parse_constant=lambda c: pytest.fail(c))
    assert doc["statistics"] == s and len(doc["samples"]["index"]) == 24


def test_executors_give_bit_identical_results(reference):
    for executor, workers in (("threads", 2), ("processes", 2)):
        other = run_montecarlo(study(), executor=executor, workers=workers, progress=False)
        assert other.statistics == reference.statistics, executor
        same_table(other.samples, reference.samples)
        assert other.to_json() == reference.to_json()
    different = run_montecarlo(study(seed=8), executor="serial", progress=False)
    assert different.statistics != reference.statistics


def test_failed_samples_are_reported_and_counted(monkeypatch):
    import symrv.simulate
    from symrv.simulate import IntegrationError

    real = symrv.simulate.six_dof

    def failing(vehicle, initial, *args, **kwargs):
        traj = real(vehicle, initial, *args, **kwargs)
        if vehicle.aero.Cm0 > 5e-5:
            raise IntegrationError("six_dof: the integrator failed", 1.25, {}, traj)
        return traj

    monkeypatch.setattr(symrv.simulate, "six_dof", failing)
    # Ix beyond Iy + Iz = 5.12 kg·m² is not a rigid body: those samples fail at set-up
    dispersions = {
        **STUDY["dispersions"],
        "Ix": {"distribution": "uniform", "low": 0.2, "high": 7.0},
    }
    cfg = study(dispersions=dispersions, simulation={"t_end": 2.0, "n_out": 21})
    drawn = cfg.draw()
    bad_inertia = drawn["Ix"] > 2 * cfg.vehicle.Iy
    # the invalid vehicles are found before integrating, and reported with their count
    with pytest.warns(mc.SampleWarning, match=rf"{bad_inertia.sum()} of the 24 samples"):
        result = run_montecarlo(cfg, executor="serial", progress=False)
    bad_integration = ~bad_inertia & (drawn["Cm0"] > 5e-5)
    assert bad_inertia.any() and bad_integration.any()
    failed = result.samples["failed"]
    assert np.array_equal(failed, bad_inertia | bad_integration)
    assert result.statistics["failed"] == failed.sum()
    assert result.statistics["completed"] == 24 - failed.sum()
    assert [f.index for f in result.failures] == list(np.flatnonzero(failed))
    for f in result.failures:
        assert f.parameters == {k: float(v[f.index]) for k, v in drawn.items()}
        if bad_inertia[f.index]:
            assert f.error == "ParameterError" and "triangle inequality" in f.message
            assert f.t is None
        else:
            assert f.error == "IntegrationError" and f.t == 1.25
    assert np.all(result.samples["termination"][failed] == "failure")
    assert np.all(np.isnan(result.samples["peak_total_alpha"][failed]))
    lock = result.statistics["lock_in"]
    assert lock["interval_with_failures"][1] >= lock["interval"][1]


# ----------------------------------------------------------- output, resume


def test_interrupted_run_resumes_and_equals_an_uninterrupted_run(tmp_path, monkeypatch, reference):
    out = tmp_path / "mc"
    real = mc_run._run_chunk
    calls = []

    def interrupted(config, chunk, indices, values):
        if len(calls) == 2:
            raise KeyboardInterrupt
        calls.append(chunk)
        return real(config, chunk, indices, values)

    monkeypatch.setattr(mc_run, "_run_chunk", interrupted)
    with pytest.raises(KeyboardInterrupt):
        run_montecarlo(study(), executor="serial", out_dir=out, progress=False)
    files = sorted(p.name for p in (out / "chunks").iterdir())
    assert files == ["chunk-000000.json", "chunk-000001.json"]
    assert (out / "manifest.json").exists() and not (out / "result.json").exists()

    def counting(config, chunk, indices, values):
        calls.append(chunk)
        return real(config, chunk, indices, values)

    calls.clear()
    monkeypatch.setattr(mc_run, "_run_chunk", counting)
    resumed = run_montecarlo(study(), executor="serial", out_dir=out, progress=False)
    assert sorted(calls) == [2, 3, 4]
    assert (resumed.chunks_computed, resumed.chunks_loaded) == (3, 2)
    assert resumed.statistics == reference.statistics
    same_table(resumed.samples, reference.samples)
    assert resumed.to_json() == reference.to_json()
    assert (out / "result.json").read_text() == reference.to_json()

    # one chunk lost: only it is integrated again
    (out / "chunks" / "chunk-000003.json").unlink()
    calls.clear()
    again = run_montecarlo(study(), executor="serial", out_dir=out, progress=False)
    assert calls == [3] and again.statistics == reference.statistics

    # everything present: nothing integrated
    calls.clear()
    run_montecarlo(study(), executor="serial", out_dir=out, progress=False)
    assert calls == []


def test_another_config_into_the_same_directory_is_refused(tmp_path):
    out = tmp_path / "mc"
    cfg = study(samples=4, simulation={"t_end": 1.0, "n_out": 11})
    run_montecarlo(cfg, executor="serial", out_dir=out, progress=False)
    other = study(samples=4, seed=99, simulation={"t_end": 1.0, "n_out": 11})
    with pytest.raises(ConfigError) as info:
        run_montecarlo(other, executor="serial", out_dir=out, progress=False)
    assert info.value.path == str(out / "manifest.json") and info.value.key == "config_hash"
    assert "another study" in str(info.value)

    # an edited chunk file is not mixed in: it is integrated again, with a warning
    path = out / "chunks" / "chunk-000000.json"
    clean = path.read_text()
    doc = json.loads(clean)
    doc["records"][0]["parameters"]["Cm0"] += 1e-6
    path.write_text(json.dumps(doc))
    with pytest.warns(mc.ResultFileWarning, match="not the values drawn from the seed"):
        again = run_montecarlo(cfg, executor="serial", out_dir=out, progress=False)
    assert (again.chunks_computed, again.chunks_loaded) == (1, 0)
    assert path.read_text() == clean


# ------------------------------------------------------ untrusted chunk files


def _records_removed(doc):
    doc["records"] = []


def _record_dropped(doc):
    del doc["records"][2]


def _record_duplicated(doc):
    doc["records"].append(copy.deepcopy(doc["records"][0]))


def _record_replaced_by_a_duplicate(doc):
    doc["records"][2] = copy.deepcopy(doc["records"][1])


def _records_reordered(doc):
    doc["records"][0], doc["records"][1] = doc["records"][1], doc["records"][0]


def _metric_edited(doc):
    doc["records"][1]["metrics"]["peak_total_alpha"] *= 0.5


def _locked_in_as_text(doc):
    doc["records"][1]["metrics"]["locked_in"] = "no"


def _key_missing(doc):
    del doc["records"][1]["metrics"]["termination"]


def _index_missing(doc):
    del doc["records"][1]["index"]


def _metric_as_text(doc):
    doc["records"][1]["metrics"]["roll_rate_max"] = "39.5"


def _metric_infinite(doc):  # json writes it as Infinity
    doc["records"][1]["metrics"]["lock_in_duration"] = math.inf


def _unlocked_with_a_recomputed_digest(doc):
    doc["records"][1]["metrics"]["locked_in"] = False
    doc["sha256"] = mc.chunk_digest(doc["config_hash"], 0, doc["indices"], doc["records"])


def _of_another_study(doc):
    doc["config_hash"] = "0" * 64
    doc["sha256"] = mc.chunk_digest(doc["config_hash"], 0, doc["indices"], doc["records"])


def _of_another_chunk(doc):
    doc["chunk"] = 1


def _of_the_old_format(doc):
    doc["format"] = "symrv-montecarlo/1"
    del doc["sha256"]


def _digest_removed(doc):
    del doc["sha256"]


TAMPERED = {
    "empty records": (_records_removed, "0 records for the 5 samples"),
    "a record dropped": (_record_dropped, "4 records for the 5 samples"),
    "a record duplicated": (_record_duplicated, "6 records for the 5 samples"),
    "a record replaced by a duplicate": (_record_replaced_by_a_duplicate, "index 1 where sample 2"),
    "records reordered": (_records_reordered, "index 1 where sample 0"),
    "a metric edited": (_metric_edited, "digest"),
    "locked_in = 'no'": (_locked_in_as_text, "locked_in = 'no', not a boolean"),
    "a metric missing": (_key_missing, "the metrics of sample 1"),
    "the index missing": (_index_missing, "the record of sample 1 has the keys"),
    "a metric as text": (_metric_as_text, "roll_rate_max = '39.5'"),
    "a metric infinite": (_metric_infinite, "lock_in_duration = inf"),
    "lock-in flipped, digest recomputed": (
        _unlocked_with_a_recomputed_digest,
        "locked_in = False with lock_in_duration = 5.0",
    ),
    "another study": (_of_another_study, "the chunk of another study"),
    "another chunk number": (_of_another_chunk, "chunk number 1, not 0"),
    "the old format": (_of_the_old_format, "format 'symrv-montecarlo/1'"),
    "no digest": (_digest_removed, "digest"),
}
DAMAGED = {
    "truncated": (lambda text: text[: len(text) // 2], "not a readable JSON file"),
    "empty": (lambda text: "", "not a readable JSON file"),
    "not JSON": (lambda text: "garbage\x00\x01", "not a readable JSON file"),
    "a JSON list": (lambda text: "[1, 2]", "a JSON list, not a chunk"),
    "deeply nested": (lambda text: "[" * 100_000 + "]" * 100_000, "not a readable JSON file"),
}


@pytest.fixture(scope="module")
def finished_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("finished") / "mc"
    run_montecarlo(study(), executor="serial", out_dir=out, progress=False)
    return out


def _resume_after(finished_dir, tmp_path, damage, expected):
    out = tmp_path / "mc"
    shutil.copytree(finished_dir, out)
    path = out / "chunks" / "chunk-000000.json"
    clean = path.read_text()
    damage(path)
    with pytest.warns(mc.ResultFileWarning) as record:
        resumed = run_montecarlo(study(), executor="serial", out_dir=out, progress=False)
    assert len(record) == 1  # one line, naming the file, the problem and what is done
    message = str(record[0].message)
    assert "\n" not in message and str(path) in message and expected in message, message
    assert "chunk 0 is integrated again" in message
    assert (resumed.chunks_computed, resumed.chunks_loaded) == (1, 4)
    assert path.read_text() == clean  # the chunk written again as an uninterrupted run wrote it
    return resumed


@pytest.mark.parametrize("case", list(TAMPERED))
def test_a_tampered_chunk_is_integrated_again(finished_dir, tmp_path, reference, case):
    tamper, expected = TAMPERED[case]

    def damage(path):
        doc = json.loads(path.read_text())
        tamper(doc)
        path.write_text(json.dumps(doc, indent=1))

    resumed = _resume_after(finished_dir, tmp_path, damage, expected)
    # sample 1 locks in: trusting the file would change P(lock-in)
    assert reference.samples["locked_in"][1]
    assert resumed.statistics["lock_in"] == reference.statistics["lock_in"]
    assert resumed.to_json() == reference.to_json()


@pytest.mark.parametrize("case", list(DAMAGED))
def test_a_damaged_chunk_is_integrated_again(finished_dir, tmp_path, reference, case):
    damage, expected = DAMAGED[case]
    resumed = _resume_after(
        finished_dir, tmp_path, lambda p: p.write_text(damage(p.read_text())), expected
    )
    assert resumed.to_json() == reference.to_json()


def _replace_by_a_fifo(path):
    path.unlink()
    os.mkfifo(path)  # opening it would wait for a writer for ever


def _replace_by_a_directory(path):
    path.unlink()
    path.mkdir()
    (path / "x").write_text("{}")


def _make_huge(path):
    with path.open("a") as fh:
        fh.write(" " * (5 * 16 * 1024 + 2**20))


PATH_DAMAGE = {
    "undecodable bytes": (lambda p: p.write_bytes(b"\xff\xfe\x00"), "not UTF-8"),
    "a FIFO": (_replace_by_a_fifo, "not a regular file"),
    "a directory": (_replace_by_a_directory, "not a regular file"),
    "larger than a chunk can be": (_make_huge, "larger than"),
}


@pytest.mark.parametrize("case", list(PATH_DAMAGE))
def test_a_chunk_that_is_no_plain_file_is_integrated_again(finished_dir, tmp_path, reference, case):
    damage, expected = PATH_DAMAGE[case]
    if case == "a FIFO" and not hasattr(os, "mkfifo"):
        pytest.skip("no FIFOs here")
    if case == "a directory":  # the directory is in the way of the file written again
        with pytest.raises(OSError, match=r"chunk-000000\.json"):
            _resume_after(finished_dir, tmp_path, damage, expected)
        return
    resumed = _resume_after(finished_dir, tmp_path, damage, expected)
    assert resumed.to_json() == reference.to_json()


def test_a_corrupt_manifest_is_written_again_and_the_chunks_kept(finished_dir, tmp_path, reference):
    out = tmp_path / "mc"
    shutil.copytree(finished_dir, out)
    manifest = out / "manifest.json"
    clean = manifest.read_text()
    manifest.write_text(clean[:40])
    with pytest.warns(mc.ResultFileWarning, match="manifest.json: not a readable JSON file"):
        resumed = run_montecarlo(study(), executor="serial", out_dir=out, progress=False)
    assert (resumed.chunks_computed, resumed.chunks_loaded) == (0, 5)
    assert manifest.read_text() == clean and resumed.to_json() == reference.to_json()


def test_a_clean_resume_warns_of_nothing(finished_dir, tmp_path, reference):
    out = tmp_path / "mc"
    shutil.copytree(finished_dir, out)
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        resumed = run_montecarlo(study(), executor="serial", out_dir=out, progress=False)
    assert (resumed.chunks_computed, resumed.chunks_loaded) == (0, 5)
    assert resumed.to_json() == reference.to_json()


def test_chunk_files_carry_the_study_hash_and_the_digest_of_their_records(finished_dir):
    doc = json.loads((finished_dir / "chunks" / "chunk-000002.json").read_text())
    assert doc["format"] == "symrv-montecarlo-chunk/2" and doc["config_hash"] == study().digest()
    assert doc["chunk"] == 2 and doc["indices"] == [10, 11, 12, 13, 14]
    assert doc["sha256"] == mc.chunk_digest(study().digest(), 2, doc["indices"], doc["records"])
    assert mc.chunk_digest(study().digest(), 3, doc["indices"], doc["records"]) != doc["sha256"]


# ------------------------------------------------------ interrupts, failures


def _cvodes_interrupt_at(call, first_chunk):
    """six_dof that receives SIGINT at its call number ``call`` (once ``first_chunk`` is
    written) and, like CasADi's CVODES, turns the KeyboardInterrupt of its right-hand side
    into an integrator failure."""
    import symrv.simulate
    from symrv.simulate import IntegrationError

    real = symrv.simulate.six_dof
    calls = []

    def six_dof(vehicle, initial, *args, **kwargs):
        calls.append(None)
        if len(calls) == call + 1:
            deadline = time.monotonic() + 10.0
            while not first_chunk.exists() and time.monotonic() < deadline:
                time.sleep(0.01)
            try:
                os.kill(os.getpid(), signal.SIGINT)
                time.sleep(0.5)  # the handler runs here (main thread) or in the waiting thread
            except KeyboardInterrupt:
                pass
            raise IntegrationError(
                'six_dof: the integrator failed at t = 0.5 s: CVode returned "CV_RHSFUNC_FAIL"',
                0.5,
                {},
                None,
            )
        return real(vehicle, initial, *args, **kwargs)

    return six_dof


@pytest.mark.parametrize("executor", ["serial", "threads"])
def test_an_interrupt_inside_the_integrator_is_not_a_sample_failure(
    tmp_path, monkeypatch, executor
):
    import symrv.simulate

    # the test process must take SIGINT as Python does by default; if an earlier test left it
    # ignored, say so here rather than as a missing interrupt
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler, signal.getsignal(
        signal.SIGINT
    )
    # one worker thread: the samples are integrated in order; sample 6 (chunk 1) is interrupted
    cfg = study(samples=8, chunk_size=4, simulation={"t_end": 1.0, "n_out": 11})
    out = tmp_path / "mc"
    first = out / "chunks" / "chunk-000000.json"
    monkeypatch.setattr(symrv.simulate, "six_dof", _cvodes_interrupt_at(6, first))
    with pytest.raises(mc.MonteCarloInterrupted) as info:
        run_montecarlo(cfg, executor=executor, workers=1, out_dir=out, progress=False)
    assert (info.value.completed, info.value.samples, info.value.out_dir) == (4, 8, out)
    assert "interrupted after 4 of 8 samples; rerun with the same out_dir" in str(info.value)
    assert isinstance(info.value, KeyboardInterrupt)
    files = sorted((out / "chunks").glob("chunk-*.json"))
    assert [f.name for f in files] == ["chunk-000000.json"]
    assert not any("failure" in r for r in json.loads(files[0].read_text())["records"])
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler  # restored


def test_a_study_whose_every_sample_fails_raises(monkeypatch, capsys, tmp_path):
    import symrv.simulate
    from symrv.cli import main
    from symrv.simulate import IntegrationError

    def failing(vehicle, initial, *args, **kwargs):
        raise IntegrationError("six_dof: the integrator failed at t = 0.25 s", 0.25, {}, None)

    monkeypatch.setattr(symrv.simulate, "six_dof", failing)
    cfg = study(samples=3, chunk_size=2)
    with pytest.raises(mc.MonteCarloFailedError) as info:
        run_montecarlo(cfg, executor="serial", progress=False)
    assert "every one of the 3 samples failed (3 IntegrationError" in str(info.value)
    assert info.value.result.statistics["failed"] == 3
    assert [f.t for f in info.value.result.failures] == [0.25] * 3

    status = main(["montecarlo", str(_toml(tmp_path)), "--executor", "serial", "--no-progress"])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 1 and len(err) == 1
    assert err[0].startswith("symrv montecarlo: error: ") and "every one of the 6" in err[0]


def test_failures_of_the_environment_are_not_kept(monkeypatch, tmp_path):
    import symrv.simulate

    real = symrv.simulate.six_dof

    def unwritable_cache(*args, **kwargs):
        raise FileNotFoundError(2, "No such file or directory", "/cache/x.so")

    cfg = study(samples=4, chunk_size=2, simulation={"t_end": 1.0, "n_out": 11})
    out = tmp_path / "mc"
    monkeypatch.setattr(symrv.simulate, "six_dof", unwritable_cache)
    with pytest.warns(mc.ResultFileWarning, match="2 chunks not written"):
        with pytest.raises(mc.MonteCarloFailedError, match="4 FileNotFoundError"):
            run_montecarlo(cfg, executor="serial", out_dir=out, progress=False)
    assert list((out / "chunks").glob("chunk-*.json")) == []
    monkeypatch.setattr(symrv.simulate, "six_dof", real)
    again = run_montecarlo(cfg, executor="serial", out_dir=out, progress=False)
    assert (again.chunks_computed, again.statistics["failed"]) == (2, 0)


def test_processes_write_chunks_incrementally(tmp_path, reference):
    out = tmp_path / "mc"
    result = run_montecarlo(study(), executor="processes", workers=2, out_dir=out, progress=False)
    assert len(list((out / "chunks").glob("chunk-*.json"))) == 5
    manifest = json.loads((out / "manifest.json").read_text())
    assert manifest["config_hash"] == study().digest() and manifest["seed"] == 7
    assert result.statistics == reference.statistics


def test_bad_executor_arguments():
    cfg = study(samples=1)
    with pytest.raises(ValueError, match="executor"):
        run_montecarlo(cfg, executor="cluster", progress=False)
    with pytest.raises(ValueError, match="workers"):
        run_montecarlo(cfg, executor="threads", workers=0, progress=False)
    with pytest.raises(ValueError, match="own workers"):
        run_montecarlo(cfg, scheduler="tcp://127.0.0.1:1", workers=2, progress=False)
    with pytest.raises(ValueError, match="needs executor='dask'"):
        run_montecarlo(cfg, executor="threads", scheduler="tcp://127.0.0.1:1", progress=False)


# ---------------------------------------------------------------------- CLI


def _toml(tmp_path, extra=""):
    path = tmp_path / "study.toml"
    path.write_text(
        'title = "cli"\nseed = 3\nsamples = 6\nchunk_size = 3\n'
        '[vehicle]\nname = "rvrtv"\n'
        '[initial]\naltitude = "180000 ft"\nvelocity = "21600 ft/s"\n'
        'flight_path_angle = "-20.6 deg"\np = "3 turn/s"\n'
        '[simulation]\nt_end = "2 s"\nmode = "straight"\nn_out = 21\n'
        "[dispersions]\n"
        'z_cg = { distribution = "normal", mean = 0.0, sd = "0.5 mm" }\n' + extra,
        encoding="utf-8",
    )
    return path


def test_cli_montecarlo_json(tmp_path, capsys):
    from symrv.cli import main

    path = _toml(tmp_path)
    out = tmp_path / "out"
    status = main(
        [
            "montecarlo",
            str(path),
            "--executor",
            "serial",
            "--json",
            "--no-progress",
            "--out",
            str(out),
        ]
    )
    captured = capsys.readouterr()
    assert status == 0 and captured.err == ""
    doc = json.loads(captured.out)
    assert doc["statistics"]["samples"] == 6 and doc["seed"] == 3
    assert captured.out == (out / "result.json").read_text()
    # a rerun resumes: it says so on stderr, draws no bar and rates only what it integrated
    status = main(["montecarlo", str(path), "--executor", "serial", "--out", str(out)])
    captured = capsys.readouterr()
    assert status == 0 and "nothing integrated, 2 chunks resumed" in captured.out
    assert "per minute" not in captured.out
    assert "roll lock-in probability" in captured.out
    assert (
        captured.err == f"cli: resuming from {out}: 2 of 2 chunks (6 of 6 samples) already done\n"
    )
    (out / "chunks" / "chunk-000001.json").unlink()
    status = main(
        ["montecarlo", str(path), "--executor", "serial", "--no-progress", "--out", str(out)]
    )
    text = capsys.readouterr().out
    assert status == 0 and re.search(
        r"; 3 samples integrated in [\d.]+ s \(\d+ per minute\), 1 chunks resumed", text
    )


def test_cli_montecarlo_bad_input_exits_2_with_one_line(tmp_path, capsys):
    from symrv.cli import main

    path = _toml(tmp_path, 'Cm0 = { distribution = "uniform", low = 1.0, high = 0.0 }\n')
    status = main(["montecarlo", str(path), "--no-progress"])
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and len(err) == 1
    assert err[0].startswith("symrv montecarlo: error:")
    assert str(path) in err[0] and "dispersions.Cm0.high" in err[0]
