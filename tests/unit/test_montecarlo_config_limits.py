"""Bad study files: one ConfigError naming the file, key, value and expectation, before
any integration; sizes and values bounded; dispersions that leave no valid sample refused."""

from __future__ import annotations

import math

import pytest

from symrv import ConfigError
from symrv.montecarlo import LIMITS, MonteCarloConfig, SimulationSettings, run_montecarlo

#: The study: table → key → TOML text of the value.
BASE = {
    "": {"seed": "1", "samples": "4"},
    "vehicle": {"name": '"rvrtv"'},
    "initial": {"altitude": "54864.0", "velocity": "6583.68", "flight_path_angle": '"-20.6 deg"'},
    "simulation": {
        "t_end": "1.0",
        "mode": '"straight"',
        "atmosphere": '"exponential"',
        "n_out": "11",
    },
    "lock_in": {},
    "dispersions": {"z_cg": '{ distribution = "normal", mean = 0.0, sd = "0.5 mm" }'},
}


def _file(tmp_path, **changes):
    """The study with ``changes`` ({"simulation.n_out": "TOML text", "samples": ...})."""
    tables = {name: dict(keys) for name, keys in BASE.items()}
    for dotted, text in changes.items():
        table, _, key = dotted.rpartition(".")
        tables[table][key] = text
    lines = [f"{k} = {v}" for k, v in tables.pop("").items()]
    for name, keys in tables.items():
        lines += [f"[{name}]", *(f"{k} = {v}" for k, v in keys.items())]
    path = tmp_path / "study.toml"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


@pytest.fixture
def no_integration(monkeypatch):
    import symrv.simulate

    def refuse(*args, **kwargs):
        raise AssertionError("integrated before the study was checked")

    monkeypatch.setattr(symrv.simulate, "six_dof", refuse)


LONG = "x" * 300
CASES = {
    # distribution specs of the wrong type
    "distribution as a list": (
        {"dispersions.Cm0": '{ distribution = ["uniform"], low = 0.0, high = 1e-4 }'},
        "dispersions.Cm0.distribution",
        "['uniform']",
        "one of 'normal', 'uniform', 'fixed'",
    ),
    "distribution as a number": (
        {"dispersions.Cm0": "{ distribution = 3, low = 0.0, high = 1e-4 }"},
        "dispersions.Cm0.distribution",
        "3",
        "one of 'normal', 'uniform', 'fixed'",
    ),
    "an unbounded uniform width": (
        {"dispersions.Cm0": '{ distribution = "uniform", low = -1e308, high = 1e308 }'},
        "dispersions.Cm0.high",
        "1e+308",
        "a finite number",
    ),
    "a huge integer mean": (
        {"dispersions.Cm0": f'{{ distribution = "normal", mean = {10**400}, sd = 1.0 }}'},
        "dispersions.Cm0.mean",
        "<an integer of 401 digits>",
        "must be finite",
    ),
    # vehicle names
    "a vehicle name too long for a file name": (
        {"vehicle.name": f'"{LONG}"'},
        "vehicle.name",
        "'xxxxxxxx",
        "File name too long",
    ),
    "a vehicle name beyond 1024 characters": (
        {"vehicle.name": f'"{"y" * 2000}"'},
        "vehicle.name",
        "'yyyyyyyy",
        "at most 1024 characters",
    ),
    "a vehicle name with a NUL": (
        {"vehicle.name": '"rv\\u0000rtv"'},
        "vehicle.name",
        "'rv\\x00rtv'",
        "no NUL",
    ),
    "a huge integer vehicle value": (
        {"vehicle.z_cg": str(10**400)},
        "vehicle.z_cg",
        "<an integer of 401 digits>",
        "must be finite",
    ),
    # sizes
    "samples = 2**62": (
        {"samples": "4611686018427387904"},
        "samples",
        "4611686018427387904",
        "an integer 1 ≤ samples ≤ 1000000",
    ),
    "samples beyond 64 bits": (
        {"samples": str(10**30)},
        "samples",
        str(10**30),
        "an integer 1 ≤ samples ≤ 1000000",
    ),
    "a seed beyond 64 bits": (
        {"seed": str(2**64)},
        "seed",
        str(2**64),
        f"0 ≤ seed ≤ {2**64 - 1}",
    ),
    "chunk_size = 0": ({"chunk_size": "0"}, "chunk_size", "0", "1 ≤ chunk_size"),
    "n_out = 10**12": (
        {"simulation.n_out": "1000000000000"},
        "simulation.n_out",
        "1000000000000",
        "an integer 2 ≤ n_out ≤ 100000",
    ),
    # values
    "atmosphere = 1e308": (
        {"simulation.atmosphere": "1e308"},
        "simulation.atmosphere",
        "1e+308",
        "a constant density 0 ≤ ρ ≤ 100 kg/m³",
    ),
    "atmosphere = nan": (
        {"simulation.atmosphere": "nan"},
        "simulation.atmosphere",
        "nan",
        "0 ≤ ρ ≤ 100",
    ),
    "atmosphere of an unknown name": (
        {"simulation.atmosphere": '"us1967"'},
        "simulation.atmosphere",
        "'us1967'",
        "one of 'us1976', 'exponential'",
    ),
    "a huge integer atmosphere": (
        {"simulation.atmosphere": str(10**400)},
        "simulation.atmosphere",
        "<an integer of 401 digits>",
        "0 ≤ ρ ≤ 100",
    ),
    "t_end = 1e308": (
        {"simulation.t_end": "1e308"},
        "simulation.t_end",
        "1e+308",
        "≤ 100000 s",
    ),
    "rtol = 1e-300": (
        {"simulation.rtol": "1e-300"},
        "simulation.rtol",
        "1e-300",
        "1e-14 ≤ rtol ≤ 0.1",
    ),
    "atol = 10": ({"simulation.atol": "10.0"}, "simulation.atol", "10.0", "≤ 1"),
    "max_total_alpha = 400 deg": (
        {"simulation.max_total_alpha": '"400 deg"'},
        "simulation.max_total_alpha",
        "'400 deg'",
        "(180°)",
    ),
    "a ground event above the entry": (
        {"simulation.stop_altitude": "1e6"},
        "simulation.stop_altitude",
        "1000000.0",
        "below the initial altitude",
    ),
    "a huge integer band": (
        {"lock_in.band": str(10**400)},
        "lock_in.band",
        "<an integer of 401 digits>",
        "must be finite",
    ),
    "a title of 300 characters": (
        {"title": f'"{LONG}"'},
        "title",
        "'xxxxxxxx",
        "at most 200 characters",
    ),
    "a title of two lines": (
        {"title": '"two\\nlines"'},
        "title",
        "'two\\nlines'",
        "one line of text",
    ),
}


@pytest.mark.parametrize("case", list(CASES))
def test_a_bad_study_value_is_one_clear_error(tmp_path, no_integration, case):
    parts, key, shown, expected = CASES[case]
    path = _file(tmp_path, **parts)
    with pytest.raises(ConfigError) as info:
        run_montecarlo(path, executor="serial", progress=False)
    err = info.value
    assert err.path == str(path) and err.key == key
    message = str(err)
    assert "\n" not in message
    assert message.startswith(f"{path}: {key} = ")
    assert shown in message and expected in message, message
    # the value is echoed cut to 80 characters
    echoed = message[len(f"{path}: {key} = ") :].split(": expected ", 1)[0]
    assert len(echoed) <= 80, echoed


def test_an_integer_of_more_digits_than_python_reads_is_one_clear_error(tmp_path):
    path = tmp_path / "study.toml"
    path.write_text(f"seed = {'9' * 5000}\n", encoding="utf-8")
    with pytest.raises(ConfigError) as info:
        MonteCarloConfig.from_toml(path)
    assert info.value.path == str(path) and info.value.key == "(syntax)"
    assert len(str(info.value)) < 300 and "\n" not in str(info.value)


def test_a_long_unknown_key_is_cut_in_the_message(tmp_path):
    path = _file(tmp_path, **{"k" * 500: "1"})
    with pytest.raises(ConfigError) as info:
        MonteCarloConfig.from_toml(path)
    assert info.value.key.startswith("kkkk")
    assert len(str(info.value).split(": expected")[0]) < len(str(path)) + 200


def test_the_limits_hold_for_studies_built_in_code():
    with pytest.raises(ValueError, match=r"samples = 4611686018427387904: expected an integer"):
        MonteCarloConfig(
            vehicle=None, initial=None, simulation=None, dispersions=(), samples=2**62, seed=0
        )
    with pytest.raises(ValueError, match=r"n_out = 1000000000000: expected an integer 2"):
        SimulationSettings(t_end=1.0, n_out=10**12)
    with pytest.raises(ValueError, match=r"atmosphere = 1e\+308"):
        SimulationSettings(t_end=1.0, atmosphere=1e308)
    with pytest.raises(ValueError, match="t_end"):
        SimulationSettings(t_end=math.inf)
    assert LIMITS["samples"] == 10**6 and LIMITS["n_out"] == 10**5


# ------------------------------------------- dispersions that leave no valid sample


@pytest.mark.parametrize(
    ("dispersions", "key", "reason"),
    [
        # Ix beyond Iy + Iz = 5.12 kg·m²: no rigid body
        (
            ("Ix", '{ distribution = "uniform", low = 6.0, high = 7.0 }'),
            "dispersions.Ix",
            "triangle inequality",
        ),
        # every entry above the top of the us1976 atmosphere
        (
            ("altitude", '{ distribution = "uniform", low = "90 km", high = "95 km" }'),
            "dispersions.altitude",
            "us1976",
        ),
        (
            ("principal_axis_tilt_xz", '{ distribution = "fixed", value = "50 deg" }'),
            "dispersions.principal_axis_tilt_xz",
            "45 deg",
        ),
    ],
)
def test_dispersions_that_leave_no_valid_sample_are_refused_up_front(
    tmp_path, no_integration, dispersions, key, reason
):
    name, spec = dispersions
    atmosphere = '"us1976"' if name == "altitude" else '"exponential"'
    path = _file(tmp_path, **{f"dispersions.{name}": spec, "simulation.atmosphere": atmosphere})
    with pytest.raises(ConfigError) as info:
        run_montecarlo(path, executor="serial", progress=False)
    message = str(info.value)
    assert info.value.path == str(path) and info.value.key == key
    assert "all 4 are invalid" in message and reason in message and "\n" not in message


def test_cli_refuses_a_study_of_invalid_samples_with_one_line(tmp_path, capsys, no_integration):
    from symrv.cli import main

    ix = '{ distribution = "uniform", low = 6.0, high = 7.0 }'
    path = _file(tmp_path, **{"dispersions.Ix": ix})
    out = tmp_path / "out"
    status = main(
        ["montecarlo", str(path), "--executor", "serial", "--no-progress", "--out", str(out)]
    )
    err = capsys.readouterr().err.strip().splitlines()
    assert status == 2 and len(err) == 1
    assert err[0].startswith(f"symrv montecarlo: error: {path}: dispersions.Ix = ")
    assert not out.exists()  # refused before anything was written
