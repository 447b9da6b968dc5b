"""Fuzzing the input boundaries: vehicle files, unit strings, study files and command lines.

Every input either works or gives one clean error (``ConfigError`` / ``ValueError``
with a one-line message naming what was expected, and the file; for the command line
an exit status of 2 — or 1 for a documented integration failure — and one line on
stderr): never another exception, never a hang, never a non-finite value accepted.

The suite runs a bounded number of cases of each fuzzer; a long campaign, driven by
hypothesis itself (generation only, no shrinking, every outcome counted), runs with
``python -m tests.property.test_fuzz_inputs 10000`` (the total number of cases, split
between the fuzzers as :data:`CAMPAIGN_SPLIT` says).
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import io
import json
import math
import re
import signal
import sys
import tempfile
import time
import tomllib
from collections import Counter
from pathlib import Path

import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import seed as hypothesis_seed
from hypothesis import strategies as st

from symrv.config import ConfigError, load_vehicle, parse_quantity
from symrv.montecarlo import DISTRIBUTIONS, PARAMETERS, MonteCarloConfig
from symrv.vehicles import names, path

SUITE_EXAMPLES = 150
_SETTINGS = settings(
    max_examples=SUITE_EXAMPLES,
    deadline=None,
    derandomize=True,
    database=None,
    suppress_health_check=[HealthCheck.too_slow],
)

KINDS = tuple(
    "mass length area inertia angle coefficient per_radian speed angular_rate time density".split()
)

#: Longest message of a clean error.
MESSAGE_LIMIT = 600

# ----------------------------------------------------------------- strategies: units, vehicles

# fmt: off
_UNITS = ["kg", "g", "lb", "slug", "m", "ft", "in", "km", "kft", "s", "min", "h", "rad", "deg",
          "rev", "revolution", "rpm", "Hz", "N", "lbf", "psf", "Pa", "K", "percent", "pi", "c",
          "g0", "e", "hbar", "dimensionless", "ft2", "mile", "nmi", "knot", "arcsec", "x",
          "kilogram", "meter", "foot", "second", "degree", "radian", "slug_ft", "µm", "Å"]
_OPS = ["*", "/", "**", "^", " ", "(", ")", "**-1", "**2", "**400", "^3", "/ /", "**1e9"]
_NUMBERS = ["1", "-2.5", "1e308", "1e309", "-0", "0.0", "3.14e-320", "5e-324", "nan", "inf",
            "1_000", "0x10", "1e", ".5", "12345678901234567890", "9" * 400, "+7", "1.", ""]
# fmt: on


@st.composite
def unit_strings(draw) -> str:
    if draw(st.integers(0, 3)) == 0:  # well formed: "number unit[/unit][**power]"
        number = draw(st.floats(-1e6, 1e6).map(repr) | st.sampled_from(_NUMBERS[:8]))
        unit = draw(st.sampled_from(_UNITS))
        per = draw(st.sampled_from(["", "", "/s", "/rad", "/ft**3", "*ft**2", "/min"]))
        power = draw(st.sampled_from(["", "", "**2", "**-1", "**3"]))
        return f"{number} {unit}{per}{power}"
    number = draw(st.sampled_from(_NUMBERS) | st.floats(allow_nan=True).map(repr))
    parts = draw(st.lists(st.sampled_from(_UNITS) | st.sampled_from(_OPS), max_size=6))
    space = draw(st.sampled_from(["", " ", "  "]))
    text = number + space + "".join(parts)
    if draw(st.booleans()):
        text = draw(st.text(max_size=12)) + text
    return text


_VALUES = st.one_of(
    st.integers(min_value=-(10**400), max_value=10**400),
    st.floats(allow_nan=True, allow_infinity=True),
    st.booleans(),
    unit_strings(),
    st.text(max_size=30),
    st.lists(st.integers(), max_size=5),
)


def _toml_value(value) -> str:
    """TOML text of a scalar, list or table (inline), any string escaped."""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if value != value:
            return "nan"
        return {math.inf: "inf", -math.inf: "-inf"}.get(value, repr(value))
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    if isinstance(value, dict):
        return (
            "{ " + ", ".join(f"{_toml_key(k)} = {_toml_value(v)}" for k, v in value.items()) + " }"
        )
    return '"' + _escape(str(value)) + '"'


def _escape(text: str) -> str:
    out = []
    for c in text:
        if c in '"\\':
            out.append("\\" + c)
        elif ord(c) < 0x20 or ord(c) == 0x7F:
            out.append(f"\\u{ord(c):04x}")
        else:
            out.append(c)
    return "".join(out)


_BARE_KEY = re.compile(r"[A-Za-z0-9_-]+")


def _toml_key(key: str) -> str:
    return key if _BARE_KEY.fullmatch(key) else '"' + _escape(key) + '"'


_HEADERS = ["[aero]", "[mass_properties]", "[[aero]]", "[x.y.z]", "[geometry", "[]"]


def _catalogue_text(name: str) -> list[str]:
    return path(name).read_text(encoding="utf-8").splitlines()


def _flip_bytes(draw, data: bytes) -> bytes:
    raw = bytearray(data)
    for _ in range(draw(st.integers(1, 8))):
        pos = draw(st.integers(0, len(raw) - 1))
        raw[pos] = draw(st.integers(0, 255))
    return bytes(raw)


@st.composite
def vehicle_files(draw) -> bytes:
    lines = _catalogue_text(draw(st.sampled_from(names())))
    kind = draw(st.sampled_from("value value value delete add bytes dup table".split()))
    assignments = [
        k for k, line in enumerate(lines) if "=" in line and not line.lstrip().startswith("#")
    ]
    if kind == "value" and assignments:
        for _ in range(draw(st.integers(1, 3))):
            k = draw(st.sampled_from(assignments))
            key = lines[k].split("=", 1)[0]
            lines[k] = f"{key}= {_toml_value(draw(_VALUES))}"
    elif kind == "delete" and assignments:
        del lines[draw(st.sampled_from(assignments))]
    elif kind == "add":
        key = draw(st.sampled_from("Ix CA z_cg x_cg length mass d bogus Cm_alfa allow S".split()))
        at = draw(st.integers(0, len(lines)))
        lines.insert(at, f"{key} = {_toml_value(draw(_VALUES))}")
    elif kind == "dup" and assignments:
        k = draw(st.sampled_from(assignments))
        lines.insert(k, lines[k])
    elif kind == "table":
        header = draw(st.sampled_from(_HEADERS))
        lines.insert(draw(st.integers(0, len(lines))), header)
    data = ("\n".join(lines) + "\n").encode("utf-8")
    if kind == "bytes":
        data = _flip_bytes(draw, data)
    return data


# ----------------------------------------------------------------- strategies: study files

_EXAMPLE_STUDY = (
    Path(__file__).resolve().parents[2] / "symrv" / "examples" / "montecarlo_rvrtv.toml"
)

#: Studies that load, the starting points of the mutations.
_BASE_STUDIES: list[dict] = [
    tomllib.loads(_EXAMPLE_STUDY.read_text(encoding="utf-8")),
    {
        "seed": 0,
        "samples": 1,
        "vehicle": {"name": "thesis_table1"},
        "initial": {"altitude": 30000.0, "velocity": 6583.7},
        "simulation": {"t_end": 1.0},
    },
    {
        "title": "every option",
        "seed": 2**64 - 1,
        "samples": 40,
        "chunk_size": 7,
        "vehicle": {"name": "vehicle.toml", "z_cg": "0.00125 m", "Cm0": 0.0},
        "initial": {
            "altitude": "60 km",
            "velocity": "6 km/s",
            "flight_path_angle": "-30 deg",
            "heading": 0.1,
            "bank": "5 deg",
            "alpha": "2 deg",
            "beta": 0.01,
            "p": "1080 deg/s",
            "q": 0.0,
            "r": "0 rad/s",
        },
        "simulation": {
            "t_end": "2 s",
            "mode": "full",
            "atmosphere": "exponential",
            "earth": "spherical",
            "integrator": "cvodes",
            "method": "bdf",
            "rtol": 1e-6,
            "atol": 1e-9,
            "n_out": 21,
            "stop_altitude": False,
            "max_total_alpha": False,
        },
        "lock_in": {"band": 0.2, "dwell": "0.5 s"},
        "statistics": {"confidence": 0.9},
        "dispersions": {
            "mass": {"distribution": "uniform", "low": "30 kg", "high": "35 kg"},
            "Ix": {"distribution": "normal", "mean": 0.26, "sd": 0.001},
            "principal_axis_tilt_xy": {"distribution": "fixed", "value": "0.1 deg"},
            "velocity": {"distribution": "normal", "mean": "6 km/s", "sd": "10 m/s"},
            "Cl_p": {"distribution": "uniform", "low": -0.01, "high": 0.0},
        },
    },
    {
        "seed": 7,
        "samples": 3,
        "vehicle": {"name": "glover_body"},
        "initial": {"altitude": 0.0, "velocity": "1000 ft/s"},
        "simulation": {"t_end": 0.5, "mode": "frozen", "atmosphere": 0.02, "n_out": 2},
        "dispersions": {"altitude": {"distribution": "fixed", "value": "1 km"}},
    },
]

#: Keys a study may have, and some it may not: for additions.
# fmt: off
_STUDY_KEYS = sorted(
    {
        "title", "seed", "samples", "chunk_size", "vehicle", "initial", "simulation", "lock_in",
        "statistics", "dispersions", "name", "t_end", "mode", "atmosphere", "earth",
        "integrator", "method", "rtol", "atol", "n_out", "stop_altitude", "max_total_alpha",
        "band", "dwell", "confidence", "distribution", "mean", "sd", "low", "high", "value",
        "sampels", "Seed", "bogus", "", "x" * 300, "z_cg", "Jxz", "altitude", "velocity",
        *PARAMETERS,
    }
)
# fmt: on

# fmt: off
_SPECIAL_VALUES = [
    2**62, 10**12, 2**63, 2**64 - 1, 2**64, -(2**63), 10**400, -(10**400), 10**6, 10**6 + 1,
    10**5, 10**5 + 1, -1, 0, 1, 2, 3, -0.0, 0.0, 1e308, -1e308, 5e-324, 1e-15, 0.1, 0.999999,
    1.0, math.nan, math.inf, -math.inf, True, False, "", " ", "x" * 300, "a" * 1025, "nan",
    "inf", "1e3", "1000", "normal", "uniform", "fixed", "Normal", "uniforme", "lognormal",
    ["uniform"], ["normal", 0.0, 1.0], [], [1, 2], [math.nan], {}, {"distribution": "normal"},
    {"distribution": "fixed", "value": 1.0}, {"value": 1.0}, "80 deg", "180.0001 deg",
    "-1 deg", "3 turn/s", "3 Hz", "18 1/s", "-1 s", "0 s", "1e5 s", "100001 s", "1e-300 s",
    "nan s", "inf ft", "1e400 m", "-20.6 deg", "0.5 mm", "1 slug", "0.54 slug*ft**2",
    "0.0027 slug/ft**3", "100 kg/m**3", "us1976", "exponential", "straight", "frozen",
    "full", "spherical", "flat", "none", "extrapolation", "cvodes", "rk", "idas",
    "collocation", "adams", "bdf", "rvrtv", "vehicle.toml", "line\nbreak", "tab\there",
    "\u0000", "\u202e", "\U0001f680",
]
# fmt: on

_STUDY_VALUES = st.one_of(
    st.sampled_from(_SPECIAL_VALUES),
    st.integers(-(2**70), 2**70),
    st.integers(0, 2000),
    st.floats(allow_nan=True, allow_infinity=True),
    unit_strings(),
    st.text(max_size=20),
    st.lists(st.integers() | st.floats() | st.text(max_size=5), max_size=4),
    st.dictionaries(
        st.sampled_from(["distribution", "mean", "sd", "low", "high", "value", "x"]),
        st.floats() | st.sampled_from(["normal", "uniform", "1 m"]),
        max_size=4,
    ),
)

# fmt: off
_VEHICLE_NAMES = [
    *names(), "vehicle.toml", "./vehicle.toml", "broken_vehicle.toml", "missing.toml",
    "../vehicle.toml", "missing", "RVRTV", " rvrtv", "rvrtv ", "/dev/null", "/dev/zero", "/",
    ".", "", " ", "x" * 300, "x" * 1025, "\u0000", "a\u0000b", "vehicle.toml/", "~/v.toml",
]
# fmt: on

#: Values of a dispersion's parameters by kind, some valid, some not.
_KIND_VALUES = {
    "mass": ["1 kg", "2.34 slug", "30 kg", 30.0, "-1 kg", "5 m"],
    "length": ["0.5 mm", "1.25 ft", "10 km", 0.001, "1 ft**2", "1e6 km"],
    "inertia": ["0.54 slug*ft**2", "0.3 kg*m**2", 0.26, 2.5, "1 kg"],
    "angle": ["0.2 deg", "1 rad", "45 deg", "44.9 deg", 0.01, "1 turn", "5 deg/s"],
    "coefficient": [1e-4, 0.01, -5e-4, "0.07", "1 m"],
    "per_radian": [-0.3, "0.7 /rad", 0.0, -1.8, "1 deg"],
    "speed": ["100 m/s", "21600 ft/s", 6583.7, "-1 m/s", "1 m"],
    "angular_rate": ["3 turn/s", "1080 deg/s", "1 rpm", "1 Hz", 18.85, "-20 rad/s"],
}


def _paths(doc, prefix=()) -> list[tuple]:
    """Every key path of a parsed document (tables and their keys)."""
    out = []
    for key, value in doc.items():
        out.append((*prefix, key))
        if isinstance(value, dict):
            out.extend(_paths(value, (*prefix, key)))
    return out


def _tables(doc, prefix=()) -> list[tuple]:
    out = [prefix]
    for key, value in doc.items():
        if isinstance(value, dict):
            out.extend(_tables(value, (*prefix, key)))
    return out


def _at(doc, where: tuple):
    for key in where:
        doc = doc[key]
    return doc


def study_text(doc: dict) -> str:
    """TOML text of a study document: top-level values, then one section per table."""
    lines = [
        f"{_toml_key(k)} = {_toml_value(v)}" for k, v in doc.items() if not isinstance(v, dict)
    ]
    for key, table in doc.items():
        if isinstance(table, dict):
            lines.append(f"[{_toml_key(key)}]")
            lines += [f"{_toml_key(k)} = {_toml_value(v)}" for k, v in table.items()]
    return "\n".join(lines) + "\n"


_STUDY_OPS = "set set set delete add extreme extreme distribution disperse disperse vehicle".split()

#: The keys of each table of a study (top level: ""), for an extreme value of a valid key.
_TABLE_KEYS = {
    "": ["seed", "samples", "chunk_size", "title"],
    "vehicle": [k for k, (group, _) in PARAMETERS.items() if group == "vehicle"],
    "initial": [k for k, (group, _) in PARAMETERS.items() if group == "initial"],
    "simulation": "t_end rtol atol n_out stop_altitude max_total_alpha atmosphere".split(),
    "lock_in": ["band", "dwell"],
    "statistics": ["confidence"],
}
# fmt: off
_EXTREMES = [
    1e308, -1e308, 1e200, -1e200, 1.4e154, 1e-300, 5e-324, -5e-324, 10**309, -(10**309), 2**62,
    10**12, 2**64, -1, 0, "1e300 deg", "-1e300 m", "1e200 ft/s", "1e-320 s", "1e300 kg",
    "1e300 slug*ft**2", "1e200 turn/s", "1e308 m", math.nan, math.inf, -math.inf,
]
# fmt: on


@st.composite
def _dispersion_spec(draw, parameter: str) -> dict:
    kind = PARAMETERS[parameter][1]
    dist = draw(st.sampled_from(sorted(DISTRIBUTIONS)))
    values = st.sampled_from(_KIND_VALUES.get(kind, [0.0])) | st.floats(-1e3, 1e3)
    if draw(st.integers(0, 9)) == 0:
        values = _STUDY_VALUES
    return {"distribution": dist, **{arg: draw(values) for arg in DISTRIBUTIONS[dist]}}


@st.composite
def study_files(draw) -> bytes:
    doc = json.loads(json.dumps(draw(st.sampled_from(_BASE_STUDIES))))  # a deep copy
    for _ in range(draw(st.integers(0, 3))):
        op = draw(st.sampled_from(_STUDY_OPS))
        if op == "set":
            where = draw(st.sampled_from(_paths(doc)))
            _at(doc, where[:-1])[where[-1]] = draw(_STUDY_VALUES)
        elif op == "delete":
            where = draw(st.sampled_from(_paths(doc)))
            del _at(doc, where[:-1])[where[-1]]
        elif op == "add":
            table = _at(doc, draw(st.sampled_from(_tables(doc))))
            table[draw(st.sampled_from(_STUDY_KEYS))] = draw(_STUDY_VALUES)
        elif op == "distribution":
            specs = doc.get("dispersions")
            if isinstance(specs, dict) and specs:
                spec = specs[draw(st.sampled_from(sorted(specs)))]
                if isinstance(spec, dict):
                    spec["distribution"] = draw(
                        st.sampled_from(_SPECIAL_VALUES) | st.text(max_size=8)
                    )
        elif op == "extreme":
            table = draw(st.sampled_from(sorted(_TABLE_KEYS)))
            target = doc if not table else doc.setdefault(table, {})
            if isinstance(target, dict):
                target[draw(st.sampled_from(_TABLE_KEYS[table]))] = draw(st.sampled_from(_EXTREMES))
        elif op == "disperse":
            if not isinstance(doc.get("dispersions"), dict):
                doc["dispersions"] = {}
            parameter = draw(st.sampled_from(sorted(PARAMETERS)))
            doc["dispersions"][parameter] = draw(_dispersion_spec(parameter))
        elif isinstance(doc.get("vehicle"), dict):
            doc["vehicle"]["name"] = draw(st.sampled_from(_VEHICLE_NAMES))
    text = study_text(doc)
    lines = text.splitlines()
    finish = draw(st.sampled_from(["none"] * 6 + ["bytes", "dup", "drop", "huge", "truncate"]))
    if finish == "dup":
        k = draw(st.integers(0, len(lines) - 1))
        lines.insert(k, lines[k])
    elif finish == "drop":
        del lines[draw(st.integers(0, len(lines) - 1))]
    elif finish == "huge":  # an integer literal Python refuses to read (> 4300 digits)
        k = draw(st.integers(0, len(lines) - 1))
        if "=" in lines[k]:
            lines[k] = lines[k].split("=", 1)[0] + "= " + "9" * 5000
    data = ("\n".join(lines) + "\n").encode("utf-8", "surrogatepass")
    if finish == "bytes":
        data = _flip_bytes(draw, data)
    elif finish == "truncate":
        data = data[: draw(st.integers(0, len(data)))]
    return data


# ----------------------------------------------------------------- strategies: command lines

# fmt: off
_CLI_WORDS = ["stability", "trim", "rvrtv", "thesis_table1", "nonexistent", "--altitude",
              "--velocity", "--roll-rate", "--density", "--json", "--atmosphere", "exponential",
              "us1976", "1e9", "-1", "0", "100000 ft", "21600 ft/s", "18.85", "3 rev/s", "nan",
              "inf", "--bogus", "-", "", "30 km", "1e400", "5 kg", "--fixed"]

_CLI_QUANTITIES = ["0", "-1", "1e9", "1e400", "nan", "inf", "-inf", "1_000", "30 km", "100000 ft",
                   "21600 ft/s", "6583.7", "18.85", "3 rev/s", "3 turn/s", "3 Hz", "1080 deg/s",
                   "0.02", "0.0027 slug/ft**3", "5 kg", "", " ", "-20.6 deg", "9" * 400,
                   "1e-320", "x" * 300, "infinity", "0x10", "86 km", "1000 km",
                   "1e200", "-1e200", "1e300 ft/s", "1e155 deg"]

_CLI_VEHICLES = [*names(), "vehicle.toml", "broken_vehicle.toml", "missing.toml", "-", "",
                 ".", "subdir", "/dev/null", "tiny.toml", "x" * 300, "afile"]
# fmt: on

#: Values of the flight-condition options that work.
_CLI_GOOD = {
    "--altitude": ["30 km", "100000 ft", "0", "54864", "86 km"],
    "--velocity": ["21600 ft/s", "6583.7", "1 km/s"],
    "--roll-rate": ["18.85", "3 turn/s", "1080 deg/s", "0", "-3 rad/s"],
    "--atmosphere": ["us1976", "exponential", "0.02", "0.0027 slug/ft**3"],
}

#: Study files of the command-line fuzzer: all but tiny.toml are bad.
# fmt: off
_CLI_STUDIES = ["missing.toml", "broken_study.toml", "vehicle.toml", ".", "subdir", "empty.toml",
                "not_utf8.toml", "/dev/null", "", "x" * 300, "tiny.toml"]
# fmt: on

_TINY_STUDY = """\
seed = 1
samples = 2
chunk_size = 1
[vehicle]
name = "rvrtv"
[initial]
altitude = "180000 ft"
velocity = "21600 ft/s"
[simulation]
t_end = "0.01 s"
mode = "straight"
n_out = 2
[dispersions]
z_cg = { distribution = "normal", mean = "0 mm", sd = "0.6 mm" }
"""


_COMMANDS = "stability trim montecarlo simulate cache vehicles bench words".split()
_BENCH_NAMES = ["maps", "bench_maps", "bogus", ".py", "", "--list", "--json", "maps.py", "x" * 300]
_OUT_DIRS = ["out", "afile", "missing/dir/deep", "vehicle.toml", "subdir", "/dev/null"]
_T_ENDS = ["0.001", "0.01 s", "0", "-1", "nan", "inf", "5 kg", "", "1e400"]


def _options(draw, table: dict[str, list], one_in: int = 2) -> list[str]:
    """Each option of ``table`` with a chance of one in ``one_in``, with one of its values."""
    argv: list[str] = []
    for option, values in table.items():
        if draw(st.integers(0, one_in - 1)) == 0:
            argv.append(option)
            if values:
                argv.append(draw(st.sampled_from(values)))
    return argv


@st.composite
def command_lines(draw) -> list[str]:
    """Command lines that never integrate long, derive, build, clear or benchmark."""
    command = draw(st.sampled_from(_COMMANDS))
    quantity = st.sampled_from(_CLI_QUANTITIES) | unit_strings()
    vehicle = st.sampled_from(names()) | st.sampled_from(_CLI_VEHICLES)
    if command in ("stability", "trim"):
        argv = [command, draw(vehicle)]
        for option, good in _CLI_GOOD.items():  # each present, two in three good
            if draw(st.integers(0, 9)) > 0:
                good_one = draw(st.integers(0, 2)) > 0
                argv += [option, draw(st.sampled_from(good) if good_one else quantity)]
        argv += _options(draw, {"--json": []})
        if command == "stability":
            argv += _options(draw, {"--method": ["exact", "approx", "bogus"]})
    elif command == "montecarlo":
        study = draw(st.sampled_from(_CLI_STUDIES) | st.just("tiny.toml"))
        # a study that loads runs only locally, in-process, and for milliseconds
        executors = ["serial", "threads", "bogus"]
        if study != "tiny.toml":
            executors += ["processes", "dask", ""]
        argv = ["montecarlo", study, "--executor", draw(st.sampled_from(executors))]
        argv += _options(
            draw,
            {
                "--workers": ["0", "-1", "1", "2", "x", "1e9", "99999999999999999999", ""],
                "--scheduler": ["", " ", "tcp://127.0.0.1:1", "not an address"],
                "--out": _OUT_DIRS,
                "--json": [],
                "--no-progress": [],
            },
            one_in=3,
        )
    elif command == "simulate":
        argv = ["simulate", draw(vehicle)]
        for option in ("--altitude", "--velocity"):
            if draw(st.integers(0, 9)) > 0:
                good_one = draw(st.integers(0, 2)) > 0
                argv += [option, draw(st.sampled_from(_CLI_GOOD[option]) if good_one else quantity)]
        argv += ["--t-end", draw(st.sampled_from(_T_ENDS))]
        argv += _options(
            draw,
            {
                "--roll-rate": _CLI_QUANTITIES,
                "--gamma": ["-20.6 deg", "nan", "1e9", "5 m", "1e200"],
                "--alpha": ["10 deg", "inf", "-1", "1 s", "1e200", "1e155 deg"],
                "--mode": ["full", "straight", "frozen", "bogus"],
                "--atmosphere": ["us1976", "exponential", "0.02", "-1", "nan", "1 kg"],
                "--integrator": ["cvodes", "rk", "bogus"],
                "--rtol": ["1e-8", "nan", "-1", "0", "x"],
                "--n-out": ["2", "3", "0", "1", "-5", "x", "2.5"],
                "--csv": ["missing/dir/x.csv", "subdir", "out.csv", ""],
                "--plot": ["missing/x.png", "subdir"],
                "--json": [],
            },
            one_in=4,
        )
    elif command == "cache":
        argv = ["cache", draw(st.sampled_from(["info", "info", "info", "bogus", "", "INFO"]))]
        argv += _options(draw, {"--json": []}) + _options(draw, {"--bogus": []}, one_in=6)
    elif command == "vehicles":
        argv = ["vehicles", *_options(draw, {"--json": []})]
        argv += _options(draw, {"extra": [], "--bogus": []}, one_in=6)
    elif command == "bench":  # always --list or --json: never runs a benchmark
        argv = ["bench", draw(st.sampled_from(["--list", "--json"]))]
        argv += draw(st.lists(st.sampled_from(_BENCH_NAMES), max_size=3))
    else:
        argv = draw(st.lists(st.sampled_from(_CLI_WORDS), min_size=1, max_size=9))
    if draw(st.integers(0, 9)) == 0:
        argv.insert(0, "--quiet")
    return argv


# ----------------------------------------------------------------- checks (shared with __main__)


def _clean(exc: Exception, *files: str) -> None:
    """A clean error: one line, short, naming one of ``files`` (if given)."""
    message = str(exc)
    assert "\n" not in message and len(message) < MESSAGE_LIMIT, message
    if files:
        assert any(f in message for f in files), message


def check_vehicle_file(data: bytes, directory: Path) -> str:
    """Load one file; return 'valid' or 'error', raise on anything else."""
    target = directory / "fuzzed.toml"
    target.write_bytes(data)
    try:
        vehicle = load_vehicle(target)
    except ConfigError as exc:
        _clean(exc, "fuzzed.toml")
        return "error"
    for name in ("mass", "Ix", "Iy", "Iz", "d", "S"):
        value = getattr(vehicle, name)
        assert math.isfinite(value) and value > 0, (name, value)
    json.dumps(vehicle.to_dict(), allow_nan=False)  # every field finite
    return "valid"


def check_unit_string(text: str, kind: str) -> str:
    try:
        value = parse_quantity(text, kind)
    except ValueError as exc:
        _clean(exc)
        return "error"
    assert math.isfinite(value)
    return "valid"


def prepare_directory(directory: Path) -> Path:
    """The files the study and command-line fuzzers refer to (by relative names)."""
    vehicle = path("rvrtv").read_text(encoding="utf-8")
    (directory / "vehicle.toml").write_text(vehicle, encoding="utf-8")
    broken = re.sub(r"(?m)^mass = .*$", "mass = -1", vehicle, count=1)  # the first: a mass
    (directory / "broken_vehicle.toml").write_text(broken, encoding="utf-8")
    (directory / "tiny.toml").write_text(_TINY_STUDY, encoding="utf-8")
    (directory / "broken_study.toml").write_text(
        _TINY_STUDY.replace("samples = 2", f"samples = {2**62}"), encoding="utf-8"
    )
    (directory / "empty.toml").write_bytes(b"")
    (directory / "not_utf8.toml").write_bytes(b"seed = 1\n\xff\xfe\n")
    (directory / "afile").write_text("x", encoding="utf-8")
    (directory / "subdir").mkdir(exist_ok=True)
    return directory


#: Samples of a loaded study whose vehicles and states are checked (no integration).
STUDY_SAMPLES_CHECKED = 16


def check_study_file(data: bytes, directory: Path) -> str:
    """Load one study, draw and check a few samples; 'valid' or 'error', raise on else."""
    target = directory / "study.toml"
    target.write_bytes(data)
    files = ("study.toml", "vehicle.toml")  # an error of a vehicle file names that file
    try:
        cfg = MonteCarloConfig.from_toml(target)
    except ConfigError as exc:
        _clean(exc, *files)
        return "error"
    json.dumps(cfg.canonical(), allow_nan=False)  # every setting finite
    cfg.digest()
    small = dataclasses.replace(cfg, samples=min(cfg.samples, STUDY_SAMPLES_CHECKED))
    try:
        drawn = small.draw()
        invalid = small.invalid_samples(drawn)
        assert set(drawn) == set(cfg.parameter_names)
        assert all(len(v) == small.samples for v in drawn.values())
        for i in range(small.samples):
            if i in invalid:
                continue
            vehicle, initial = small.sample_inputs({k: float(v[i]) for k, v in drawn.items()})
            # a sample not reported invalid is a finite vehicle and state
            json.dumps([vehicle.to_dict(), dataclasses.asdict(initial)], allow_nan=False)
        cfg.invalid_samples(drawn, [0])
    except ConfigError as exc:
        _clean(exc, *files)
        return "error"
    return "valid"


def check_command_line(argv: list[str], directory: Path) -> str:
    """Run ``symrv argv`` in ``directory``: 'valid' (0) or 'error' (2, or 1 documented)."""
    from symrv.cli import main

    out, err = io.StringIO(), io.StringIO()
    with (
        contextlib.chdir(directory),
        contextlib.redirect_stdout(out),
        contextlib.redirect_stderr(err),
    ):
        try:
            status = main(argv)
        except SystemExit as exc:  # argparse: usage error
            status = exc.code
    text = err.getvalue()
    assert status in (0, 1, 2), (argv, status, text[-400:])
    if status == 0 or (status == 2 and text.startswith("usage:")):
        return "valid" if status == 0 else "error"
    # one line of reason; warnings and the progress bar (\r-separated) may come before it
    lines = [
        line
        for line in text.strip().split("\n")
        if "\r" not in line and not line.startswith("symrv: warning: ")
    ]
    assert len(lines) == 1 and lines[0].startswith("symrv "), (argv, status, text[-400:])
    if status == 1:  # documented: an integration failure, or every sample of a study failed
        assert re.match(r"symrv \w+: (integration failed|error): ", lines[0]), lines[0]
    return "error"


# ----------------------------------------------------------------- the suite's share


@_SETTINGS
@given(vehicle_files())
def test_any_mutated_vehicle_file_loads_or_gives_one_config_error(data):
    with tempfile.TemporaryDirectory() as d:
        check_vehicle_file(data, Path(d))


@_SETTINGS
@given(unit_strings(), st.sampled_from(KINDS))
def test_any_unit_string_converts_to_a_finite_number_or_one_value_error(text, kind):
    check_unit_string(text, kind)


@pytest.fixture(scope="module")
def fuzz_dir():
    with tempfile.TemporaryDirectory() as d:
        yield prepare_directory(Path(d))


@settings(_SETTINGS, max_examples=SUITE_EXAMPLES)
@given(data=study_files())
def test_any_mutated_study_loads_and_draws_or_gives_one_config_error(fuzz_dir, data):
    check_study_file(data, fuzz_dir)


@pytest.mark.slow
@settings(_SETTINGS, max_examples=100)
@given(argv=command_lines())
def test_any_command_line_exits_0_or_2_with_one_line(fuzz_dir, argv):
    check_command_line(argv, fuzz_dir)


# ----------------------------------------------------------------- a long campaign

#: Share of the campaign's cases per fuzzer.
CAMPAIGN_SPLIT = {
    "vehicle files": 0.30,
    "unit strings": 0.30,
    "study files": 0.25,
    "command lines": 0.15,
}
#: Seed of the campaign (hypothesis.seed): the same cases on every run.
CAMPAIGN_SEED = 20261222
#: A case that takes longer than this is a hang ("anything else").
CASE_TIME_LIMIT = 60.0


class _Hang(BaseException):  # not an Exception: nothing in symrv may catch it
    pass


@contextlib.contextmanager
def _time_limit(seconds: float):
    def alarm(signum, frame):
        raise _Hang(f"no result after {seconds:g} s")

    previous = signal.signal(signal.SIGALRM, alarm)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


@functools.lru_cache(maxsize=1)
def _known_lines() -> set[str]:
    texts = [path(n).read_text(encoding="utf-8") for n in names()]
    texts += [study_text(doc) for doc in _BASE_STUDIES]
    return {line for text in texts for line in text.splitlines()}


def _show(case, limit: int = 300) -> str:
    """A case for a report: of a file, only the lines no base file has (its mutations)."""
    if isinstance(case, bytes):
        known = _known_lines()
        text = case.decode("utf-8", "backslashreplace")
        new = [line for line in text.splitlines() if line not in known]
        shown = f"{len(case)} bytes, lines not in the base files: {new!r}"
    else:
        shown = repr(case)
    return shown if len(shown) <= limit else shown[: limit - 1] + "…"


def _origin(exc: BaseException) -> str:
    """`` at FILE:LINE`` of the innermost frame of symrv that the exception left."""
    import traceback

    frames = [f for f in traceback.extract_tb(exc.__traceback__) if "/symrv/" in f.filename]
    return f" at {Path(frames[-1].filename).name}:{frames[-1].lineno}" if frames else ""


def _drive(name: str, strategy, check, n: int, counts: Counter) -> None:
    """Run ``check`` on ``n`` cases generated by hypothesis, counting every outcome."""

    @hypothesis_seed(CAMPAIGN_SEED)
    @settings(
        max_examples=n,
        database=None,
        deadline=None,
        phases=[Phase.generate],
        suppress_health_check=list(HealthCheck),
    )
    @given(strategy)
    def run(case):
        try:
            with _time_limit(CASE_TIME_LIMIT):
                counts[check(case)] += 1
        except (Exception, _Hang) as exc:  # anything else is a finding
            counts["anything else"] += 1
            print(
                f"{name}: {type(exc).__name__}{_origin(exc)}: {exc!s:.300} for {_show(case)}",
                flush=True,
            )

    run()


def campaign(total: int) -> dict[str, Counter]:
    """Run ``total`` cases split by :data:`CAMPAIGN_SPLIT`; print and return the counts."""
    shares = {k: int(total * v) for k, v in CAMPAIGN_SPLIT.items()}
    shares["vehicle files"] += total - sum(shares.values())
    print(
        f"campaign of {total} cases (seed {CAMPAIGN_SEED}): "
        + ", ".join(f"{v} {k}" for k, v in shares.items()),
        flush=True,
    )
    counts = {k: Counter() for k in shares}
    times = {}
    with tempfile.TemporaryDirectory() as d:
        directory = prepare_directory(Path(d))
        fuzzers = {
            "vehicle files": (vehicle_files(), lambda x: check_vehicle_file(x, directory)),
            "unit strings": (
                st.tuples(unit_strings(), st.sampled_from(KINDS)),
                lambda x: check_unit_string(*x),
            ),
            "study files": (study_files(), lambda x: check_study_file(x, directory)),
            "command lines": (command_lines(), lambda x: check_command_line(x, directory)),
        }
        for name, (strategy, check) in fuzzers.items():
            start = time.perf_counter()
            _drive(name, strategy, check, shares[name], counts[name])
            times[name] = time.perf_counter() - start
    columns = ("valid", "error", "anything else")
    header = f"{'fuzzer':<15}{'asked':>8}{'run':>8}{'valid':>8}{'clean error':>13}"
    print(f"\n{header}{'anything else':>15}{'time':>9}")
    for name, c in counts.items():
        row = f"{name:<15}{shares[name]:>8}{c.total():>8}{c['valid']:>8}{c['error']:>13}"
        print(f"{row}{c['anything else']:>15}{times[name]:>8.1f}s")
    all_ = sum(counts.values(), Counter())
    row = f"{'total':<15}{total:>8}{all_.total():>8}{all_['valid']:>8}{all_['error']:>13}"
    print(f"{row}{all_['anything else']:>15}{sum(times.values()):>8.1f}s")
    assert set(all_) <= set(columns), all_
    return counts


if __name__ == "__main__":
    campaign(int(sys.argv[1]) if len(sys.argv) > 1 else 1000)
