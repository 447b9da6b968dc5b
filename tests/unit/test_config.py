"""Unit tests of symrv.config: TOML vehicle files, units, validation errors."""

from __future__ import annotations

import math
import pickle
import textwrap
from pathlib import Path

import pint
import pytest

import symrv
from symrv import vehicles
from symrv.config import (
    ConfigError,
    load_vehicle,
    load_vehicle_data,
    parse_quantity,
    vehicle_from_mapping,
)

# Exact unit definitions (NIST SP 811): used to write the SI file independently of pint.
FT = 0.3048
LB = 0.45359237
SLUG = LB * 9.80665 / FT

ENGLISH = """\
name = "demo"
source = "unit test"

[mass_properties]
mass = "2.5 slug"
Ix = "0.2 slug*ft**2"
Iy = "1.9 slug ft^2"
Iz = "1.95 slug*ft**2"
Jxy = "0.001 slug*ft**2"
Jxz = "-0.002 slug*ft**2"
Jyz = "0.0005 slug*ft**2"
y_cg = "0.01 ft"
z_cg = "-0.005 ft"

[geometry]
d = "1.25 ft"
S = "1.3 ft**2"
length = "3.5 ft"
half_angle = "10 deg"
x_cg = "2.2 ft"

[aero]
CA = 0.06
CN_alpha = "0.031 /deg"
Cm_alpha = "-0.3 /rad"
Cm_q = -1.8
Cm0 = 0.001
Cn_beta = "0.0061 1/deg"
"""


def _si_text() -> str:
    deg = math.pi / 180.0
    return textwrap.dedent(
        f"""\
        name = "demo"
        source = "unit test"

        [mass_properties]
        mass = {2.5 * SLUG!r}
        Ix = {0.2 * SLUG * FT**2!r}
        Iy = {1.9 * SLUG * FT**2!r}
        Iz = {1.95 * SLUG * FT**2!r}
        Jxy = {0.001 * SLUG * FT**2!r}
        Jxz = {-0.002 * SLUG * FT**2!r}
        Jyz = {0.0005 * SLUG * FT**2!r}
        y_cg = {0.01 * FT!r}
        z_cg = {-0.005 * FT!r}

        [geometry]
        d = {1.25 * FT!r}
        S = {1.3 * FT**2!r}
        length = {3.5 * FT!r}
        half_angle = {10 * deg!r}
        x_cg = {2.2 * FT!r}

        [aero]
        CA = 0.06
        CN_alpha = {0.031 / deg!r}
        Cm_alpha = -0.3
        Cm_q = -1.8
        Cm0 = 0.001
        Cn_beta = {0.0061 / deg!r}
        """
    )


def _write(tmp_path: Path, text: str, name: str = "vehicle.toml") -> Path:
    path = tmp_path / name
    path.write_text(text, encoding="utf-8")
    return path


def _rel_equal(a: float, b: float, rel: float = 1e-12) -> bool:
    return a == b or abs(a - b) <= rel * max(abs(a), abs(b))


def test_si_and_english_files_give_identical_vehicles(tmp_path):
    english = load_vehicle_data(_write(tmp_path, ENGLISH, "english.toml"))
    si = load_vehicle_data(_write(tmp_path, _si_text(), "si.toml"))
    ve, vs = english.vehicle.to_dict(), si.vehicle.to_dict()
    for key in ve:
        if key == "aero":
            for name, value in ve["aero"].items():
                assert _rel_equal(value, vs["aero"][name]), name
        elif key == "name":
            assert ve[key] == vs[key]
        else:
            assert _rel_equal(ve[key], vs[key]), key
    for key, value in english.geometry.items():
        assert _rel_equal(value, si.geometry[key]), key
    # the derived yaw-plane values follow the pitch-plane ones in both files
    assert english.vehicle.aero.CY_beta == -english.vehicle.aero.CN_alpha


def test_english_values_in_si(tmp_path):
    v = load_vehicle(_write(tmp_path, ENGLISH))
    assert v.mass == pytest.approx(2.5 * 14.593902937206364, rel=1e-12)
    assert v.d == pytest.approx(0.381, rel=1e-12)
    assert v.aero.CN_alpha == pytest.approx(0.031 * 180.0 / math.pi, rel=1e-12)
    assert v.aero.Cm_alpha == -0.3
    assert v.Jxz < 0.0 and v.z_cg < 0.0


@pytest.mark.parametrize(
    ("value", "kind", "expected"),
    [
        (1.5, "length", 1.5),
        (2, "mass", 2.0),
        ("1.25 ft", "length", 0.381),
        ("1.25ft", "length", 0.381),
        ("  3 in ", "length", 0.0762),
        ("1e-3 kg", "mass", 1e-3),
        ("10 deg", "angle", math.radians(10.0)),
        ("0.2", "angle", 0.2),
        ("0.0122 /deg", "per_radian", 0.0122 * 180.0 / math.pi),
        ("0.7 /rad", "per_radian", 0.7),
        ("0.7 1/rad", "per_radian", 0.7),
        ("0.07", "coefficient", 0.07),
        ("0.54 slug*ft**2", "inertia", 0.54 * SLUG * FT**2),
        ("1 lb*ft^2", "inertia", LB * FT**2),
        ("855.3 ft**2", "area", 855.3 * FT**2),
        ("1 (ft)**2", "area", FT**2),
    ],
)
def test_parse_quantity(value, kind, expected):
    assert parse_quantity(value, kind) == pytest.approx(expected, rel=1e-12)


# ------------------------------------------------------------------ bad input

GOOD_MASS = "[mass_properties]\nmass = 30.0\nIx = 0.3\nIy = 3.0\nIz = 3.0\n"
GOOD_GEOMETRY = "[geometry]\nd = 0.4\n"
GOOD_AERO = "[aero]\nCA = 0.06\n"


def _document(mass=GOOD_MASS, geometry=GOOD_GEOMETRY, aero=GOOD_AERO, top='name = "bad"\n'):
    return top + "\n" + mass + "\n" + geometry + "\n" + aero


def _mass(old, new):
    """The good document with ``old`` of its [mass_properties] replaced by ``new``."""
    return _document(mass=GOOD_MASS.replace(old, new))


def _geometry(*lines):
    """The good document with a [geometry] table of ``lines``."""
    return _document(geometry="[geometry]\n" + "".join(f"{line}\n" for line in lines))


def _aero(*lines):
    """The good document with an [aero] table of ``lines``."""
    return _document(aero="[aero]\n" + "".join(f"{line}\n" for line in lines))


BAD_CASES = {
    # id: (document, key, value text, expectation fragment)
    "missing required key": (_mass("Iz = 3.0\n", ""), "mass_properties.Iz", "None", "missing"),
    "missing reference length": (_geometry("S = 0.1"), "geometry.d", "None", "missing"),
    "missing table": (
        'name = "bad"\n' + GOOD_MASS + GOOD_GEOMETRY,
        "aero",
        "None",
        "the [aero] table",
    ),
    "unknown aero key": (
        _aero("Cm_alfa = -0.3"),
        "aero.Cm_alfa",
        "-0.3",
        "did you mean 'Cm_alpha'?",
    ),
    "unknown mass key, case": (
        _document(mass=GOOD_MASS + "ix = 0.3\n"),
        "mass_properties.ix",
        "0.3",
        "did you mean 'Ix'?",
    ),
    "unknown top-level key": (
        _document(top='name = "bad"\nsorce = "x"\n'),
        "sorce",
        "'x'",
        "did you mean 'source'?",
    ),
    "wrong unit": (_geometry('d = "3 kg"'), "geometry.d", "'3 kg'", "a length"),
    "wrong unit for inertia": (
        _mass("Ix = 0.3", 'Ix = "0.3 kg*m"'),
        "mass_properties.Ix",
        "'0.3 kg*m'",
        "mass·length²",
    ),
    "angle unit on a constant coefficient": (
        _aero('Cm0 = "0.001 /rad"'),
        "aero.Cm0",
        "'0.001 /rad'",
        "dimensionless coefficient",
    ),
    "angle unit on a slope": (
        _aero('CN_alpha = "1.8 deg"'),
        "aero.CN_alpha",
        "'1.8 deg'",
        "per-radian",
    ),
    "negative mass": (
        _mass("mass = 30.0", 'mass = "-3 kg"'),
        "mass_properties.mass",
        "'-3 kg'",
        "positive",
    ),
    "negative inertia": (_mass("Iy = 3.0", "Iy = -3.0"), "mass_properties.Iy", "-3.0", "positive"),
    "zero reference length": (_geometry('d = "0 ft"'), "geometry.d", "'0 ft'", "positive"),
    "triangle inequality": (
        _mass("Ix = 0.3", "Ix = 6.5"),
        "mass_properties.Ix",
        "6.5",
        "Ix < Iy + Iz",
    ),
    "non-numeric text": (
        _mass("mass = 30.0", 'mass = "heavy"'),
        "mass_properties.mass",
        "'heavy'",
        "a mass",
    ),
    "number without unit for a length": (
        _geometry('d = "0.4"'),
        "geometry.d",
        "'0.4'",
        "needs a unit",
    ),
    "code in a unit string": (
        _geometry("d = \"1 __import__('os').system('true')\""),
        "geometry.d",
        "__import__",
        "not a plain 'number unit' quantity",
    ),
    "expression instead of a number": (
        _geometry('d = "2*0.2 m"'),
        "geometry.d",
        "'2*0.2 m'",
        "a length",
    ),
    "statement separator": (
        _geometry('d = "1 ft; 2 ft"'),
        "geometry.d",
        "'1 ft; 2 ft'",
        "not a plain",
    ),
    "unknown unit": (
        _geometry('d = "1 furlongz"'),
        "geometry.d",
        "'1 furlongz'",
        "not a known unit",
    ),
    "bool given as number": (_aero("CA = true"), "aero.CA", "True", "boolean"),
    "nan": (_aero("Cm_q = nan"), "aero.Cm_q", "nan", "finite"),
    "array instead of number": (_aero("CA = [0.1, 0.2]"), "aero.CA", "[0.1, 0.2]", "coefficient"),
    "note not a string": (_document() + "\n[notes]\nmass = 3\n", "notes.mass", "3", "a string"),
    "extra not a plain number": (
        _document() + '\n[extra]\nCM_pi2 = "0.07"\n',
        "extra.CM_pi2",
        "'0.07'",
        "plain finite",
    ),
    "name missing": (_document(top=""), "name", "None", "non-empty string"),
    "half angle out of range": (
        _geometry("d = 0.4", 'half_angle = "95 deg"'),
        "geometry.half_angle",
        "'95 deg'",
        "between 0 and 90 deg",
    ),
}


@pytest.mark.parametrize("case", list(BAD_CASES), ids=list(BAD_CASES))
def test_bad_input_raises_config_error_naming_everything(tmp_path, case):
    document, key, value_text, expectation = BAD_CASES[case]
    path = _write(tmp_path, document, "bad_vehicle.toml")
    with pytest.raises(ConfigError) as info:
        load_vehicle(path)
    err = info.value
    message = str(err)
    assert "bad_vehicle.toml" in message and "bad_vehicle.toml" in err.path
    assert err.key == key and key in message
    assert value_text in message
    assert expectation in message and expectation in err.expected
    assert isinstance(err, ValueError)


def test_toml_syntax_error(tmp_path):
    path = _write(tmp_path, 'name = "x"\n[aero\nCA = 1\n', "broken.toml")
    with pytest.raises(ConfigError) as info:
        load_vehicle(path)
    assert info.value.key == "(syntax)" and "broken.toml" in str(info.value)
    assert "valid TOML" in str(info.value)


def test_missing_file_and_unknown_catalogue_name(tmp_path):
    with pytest.raises(ConfigError, match="existing TOML file"):
        load_vehicle(tmp_path / "nope.toml")
    with pytest.raises(ConfigError) as info:
        load_vehicle("rvrtx")
    assert "did you mean 'rvrtv'?" in str(info.value)
    for name in vehicles.names():
        assert name in str(info.value)


def test_vehicle_from_mapping_uses_source_label():
    data = {
        "name": "m",
        "mass_properties": {"mass": 1.0, "Ix": 0.1, "Iy": 1.0, "Iz": 1.0},
        "geometry": {"d": "10 cm"},
        "aero": {"CN_alpha": 2.0},
    }
    v = vehicle_from_mapping(data, "inline-data")
    assert v.d == pytest.approx(0.1, rel=1e-12) and v.aero.CZ_alpha == -2.0 and v.name == "m"
    data["aero"] = {"CA": "x"}
    with pytest.raises(ConfigError) as info:
        vehicle_from_mapping(data, "inline-data")
    assert info.value.path == "inline-data" and info.value.key == "aero.CA"


def test_config_error_attributes_and_pickle():
    err = ConfigError("f.toml", "geometry.d", "3 kg", "a length")
    assert (err.path, err.key, err.value, err.expected) == (
        "f.toml",
        "geometry.d",
        "3 kg",
        "a length",
    )
    again = pickle.loads(pickle.dumps(err))
    assert str(again) == str(err)


def test_public_names_from_package():
    assert symrv.ConfigError is ConfigError
    assert symrv.load_vehicle is load_vehicle
    assert isinstance(symrv.load_vehicle("rvrtv"), symrv.Vehicle)


def test_notes_and_extra_are_returned(tmp_path):
    text = _document() + '\n[notes]\nmass = "guessed"\n\n[extra]\nCM_pi2 = 0.071\nn = 3\n'
    data = load_vehicle_data(_write(tmp_path, text))
    assert data.notes == {"mass": "guessed"}
    assert data.extra == {"CM_pi2": 0.071, "n": 3.0}
    assert data.name == "bad" and data.source == ""
    with pytest.raises(TypeError):
        data.extra["x"] = 1.0  # type: ignore[index]


def test_catalogue_path_helpers():
    names = vehicles.names()
    assert names == sorted(names)
    assert vehicles.path("rvrtv").name == "rvrtv.toml"
    with pytest.raises(ValueError, match="rvrtv"):
        vehicles.path("rvrtx")


@pytest.mark.parametrize(
    ("text", "kind", "si"),
    [
        ("21600 ft/s", "speed", 6583.68),
        ("3 turn/s", "angular_rate", 6 * math.pi),
        ("1080 deg/s", "angular_rate", 6 * math.pi),
        ("180 rpm", "angular_rate", 6 * math.pi),
        ("40 s", "time", 40.0),
        ("0.0027 slug/ft**3", "density", 0.0027 * 14.5939029 / 0.3048**3),
    ],
)
def test_flight_quantities_convert_to_si(text, kind, si):
    assert parse_quantity(text, kind) == pytest.approx(si, rel=1e-5)


@pytest.mark.parametrize("text", ["3 Hz", "18.85 1/s", "18.85 /s"])
def test_an_angular_rate_needs_an_angle_unit(text):
    with pytest.raises(ValueError, match="Hz and 1/s are ambiguous"):
        parse_quantity(text, "angular_rate")


# ----------------------------------------------------------------- hostile and careless files
# Each case was found by mutating vehicle files; before these checks it escaped as a
# traceback, hung, or was accepted although it is no vehicle.

HOSTILE_CASES = {
    # id: (file content (str or bytes), dotted key in the error, fragment of the expectation)
    "non-UTF-8 bytes": (b'name = "\xff\xfe"\n', "(encoding)", "UTF-8 text"),
    "integer beyond float range": (
        _mass("mass = 30.0", "mass = " + "9" * 400),
        "mass_properties.mass",
        "finite",
    ),
    "integer beyond Python's digit limit": (
        _mass("mass = 30.0", "mass = " + "9" * 5000),
        "(syntax)",
        "numbers of a sensible size",
    ),
    "integer beyond float range in [extra]": (
        _document(mass=GOOD_MASS) + "[extra]\nhuge = " + "1" + "0" * 400 + "\n",
        "extra.huge",
        "a plain finite number",
    ),
    "overflowing inertias": (
        _document(mass="[mass_properties]\nmass = 30.0\nIx = 1e308\nIy = 1.7e308\nIz = 1.7e308\n"),
        "mass_properties.Ix",
        "sum is finite",
    ),
    "nesting 600 levels": (
        'name = "x"\nv = ' + "[" * 600 + "]" * 600 + "\n",
        "(structure)",
        "nesting",
    ),
    "100,000-deep dotted key": ("a." * 100_000 + "a = 1\n", "(structure)", "dotted parts"),
    "1M-element array": ("x = [" + "1," * 1_000_000 + "]\n", "(file)", "at most"),
    "Ix = Iy + Iz exactly": (
        _document(mass="[mass_properties]\nmass = 30.0\nIx = 6.0\nIy = 3.0\nIz = 3.0\n"),
        "mass_properties.Ix",
        "strict triangle inequality",
    ),
    "negative axial force": (_aero("CA = -0.5"), "aero.CA", "non-negative"),
    "c.g. offset outside the body": (
        _document(mass=GOOD_MASS + "z_cg = 1e300\n"),
        "mass_properties.z_cg",
        "inside the body",
    ),
    "x_cg beyond the body length": (
        _geometry("d = 0.4", "length = 1.0", "x_cg = 1.5"),
        "geometry.x_cg",
        "within the body length",
    ),
    "denormal mass": (
        _mass("mass = 30.0", "mass = 5e-324"),
        "mass_properties.mass",
        "a physical vehicle",
    ),
    "a constant in a unit string": (
        _mass("mass = 30.0", 'mass = "1 kg*pi**400"'),
        "mass_properties.mass",
        "at most ±4",
    ),
    "the speed of light as a unit": (
        _geometry('d = "1e-9 c*s"'),
        "geometry.d",
        "physical constant",
    ),
}


@pytest.fixture
def alarm():
    """Fail instead of hanging: a case that used to take minutes (or forever) gets 30 s."""
    import signal

    def expired(signum, frame):
        raise AssertionError("the loader took over 30 s (quadratic parse or a blocking read)")

    previous = signal.signal(signal.SIGALRM, expired)
    signal.alarm(30)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, previous)


@pytest.mark.parametrize("case", list(HOSTILE_CASES), ids=list(HOSTILE_CASES))
def test_hostile_file_gives_one_short_config_error(tmp_path, case, alarm):
    content, key, expectation = HOSTILE_CASES[case]
    path = tmp_path / "hostile.toml"
    if isinstance(content, bytes):
        path.write_bytes(content)
    else:
        path.write_text(content, encoding="utf-8")
    with pytest.raises(ConfigError) as info:
        load_vehicle(path)
    message = str(info.value)
    assert "hostile.toml" in message and info.value.key == key, message
    assert expectation in info.value.expected, message
    assert len(message) < 400 and "\n" not in message  # one short line, values cut


def test_negative_axial_force_is_allowed_when_the_file_says_so(tmp_path):
    path = _write(tmp_path, 'allow = ["negative_CA"]\n' + _document(aero="[aero]\nCA = -0.5\n"))
    assert load_vehicle(path).aero.CA == -0.5
    with pytest.raises(ConfigError, match="checks to waive"):
        load_vehicle(_write(tmp_path, 'allow = ["everything"]\n' + _document(), "w.toml"))


@pytest.mark.parametrize("special", ["/dev/zero", "fifo", "directory"])
def test_special_files_are_refused_without_reading(tmp_path, special, alarm):
    import os

    if special == "fifo":
        path = tmp_path / "vehicle.toml"
        os.mkfifo(path)  # no writer: an open() without O_NONBLOCK would block forever
    elif special == "directory":
        path = tmp_path / "dir.toml"
        path.mkdir()
    else:
        path = Path(special)
    with pytest.raises(ConfigError, match="a regular file"):
        load_vehicle(path)


def test_read_capped_reads_regular_files_up_to_the_cap(tmp_path, alarm):
    import os

    from symrv.io import FileTooLargeError, NotRegularFileError, read_capped

    path = tmp_path / "f.bin"
    path.write_bytes(b"x" * 10)
    assert read_capped(path, 10) == b"x" * 10
    with pytest.raises(FileTooLargeError, match="larger than 9 bytes") as info:
        read_capped(path, 9)
    assert (info.value.size, info.value.limit) == (10, 9)
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)  # never waited on
    for special in (fifo, tmp_path, Path("/dev/zero")):
        with pytest.raises(NotRegularFileError):
            read_capped(special, 10)
    with pytest.raises(FileNotFoundError):
        read_capped(tmp_path / "missing", 10)


def test_error_values_are_echoed_short():
    from symrv.config import echo

    assert echo(10**5000) == "<an integer of 5001 digits>"
    assert echo(10**5000 - 1) == "<an integer of 5000 digits>"
    assert echo(2**1328) == "<an integer of 400 digits>"  # not 401: counted exactly
    assert echo(-(10**400)) == "<an integer of 401 digits>"
    assert echo(list(range(10**6))) == "<a list of 1000000 items>"
    assert len(echo("x" * 10_000)) == 80
    assert echo(1.5) == "1.5"


@pytest.mark.parametrize(
    ("text", "kind", "si"),
    [
        ("3 rev/s", "angular_rate", 3 * 2 * math.pi),
        ("180 rpm", "angular_rate", 180 * 2 * math.pi / 60),
        ("100 kft", "length", 100_000 * 0.3048),
        ("500 psf", "pressure", 500 * 4.4482216152605 / 0.3048**2),
        ("2 psi", "pressure", 2 * 4.4482216152605 / 0.0254**2),
    ],
)
def test_the_units_flight_dynamicists_use(text, kind, si):
    assert parse_quantity(text, kind) == pytest.approx(si, rel=1e-12)


def test_a_pint_quantity_is_read_as_its_magnitude_and_unit():
    ureg = pint.UnitRegistry()  # another registry than symrv's
    assert parse_quantity(ureg.Quantity(180_000, "ft"), "length") == pytest.approx(54_864.0)
    assert parse_quantity(ureg.Quantity(3, "turn/s"), "angular_rate") == pytest.approx(6 * math.pi)
    with pytest.raises(ValueError, match=r"a length .*'kilogram' has dimension \[mass\]"):
        parse_quantity(ureg.Quantity(3, "kg"), "length")
    with pytest.raises(ValueError, match="magnitude must be a finite real number"):
        parse_quantity(ureg.Quantity(float("nan"), "m"), "length")
