"""What the commands of ``symrv`` share: exit statuses, help layout, options, quantities, paths.

Each command module's ``add_commands`` adds its commands to the subcommands of
the ``symrv`` parser with :func:`add_command` (the help layout of every command,
the :data:`Command` it runs), and the options several commands share with
:func:`json_option`, :func:`one_of` and :func:`condition_options`. Quantities on
the command line are SI numbers or ``"number unit"`` strings (:func:`quantity`);
output paths are checked before any work starts (:func:`output_path`); the
frozen flight condition of ``stability`` and ``trim`` is read by :func:`condition`.

Examples
--------
>>> from symrv.cli.common import quantity
>>> quantity("2.5", "length", "--altitude")
2.5
"""

from __future__ import annotations

__all__ = [
    "ATMOSPHERES",
    "EXIT_BAD_INPUT",
    "EXIT_FAILED",
    "EXIT_INTERRUPTED",
    "EXIT_OK",
    "Command",
    "Formatter",
    "add_command",
    "condition",
    "condition_line",
    "condition_options",
    "json_option",
    "one_of",
    "output_path",
    "plot_options",
    "quantity",
    "show_progress",
    "show_warning",
]

import argparse
import logging
import sys
import tempfile
import textwrap
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeAlias

from symrv._lazy import lazy_import

if TYPE_CHECKING:
    from symrv import config, model
else:
    config = lazy_import("symrv.config")
    model = lazy_import("symrv.model")

#: Exit status: success.
EXIT_OK = 0
#: Exit status: the computation ran but failed (an integrator failure; every sample of a
#: study failed).
EXIT_FAILED = 1
#: Exit status: bad input (a file, an option, an output path), one line on stderr.
EXIT_BAD_INPUT = 2
#: Exit status: interrupted (Ctrl-C), as shells report SIGINT.
EXIT_INTERRUPTED = 130

#: Atmosphere models of ``--atmosphere`` (anything else is a constant density).
ATMOSPHERES = ("us1976", "exponential")


class Formatter(argparse.HelpFormatter):
    """Help text wrapped at spaces only: options like ``--roll-rate`` stay whole."""

    def _split_lines(self, text: str, width: int) -> list[str]:
        text = self._whitespace_matcher.sub(" ", text).strip()
        return textwrap.wrap(text, width, break_on_hyphens=False, break_long_words=False)

    def _fill_text(self, text: str, width: int, indent: str) -> str:
        return "\n".join(indent + line for line in self._split_lines(text, width - len(indent)))


#: What runs a command: called with the parsed options (``args.func(args)``), it returns
#: the exit status; bad input raises :class:`ValueError` (exit status 2, :func:`symrv.cli.main`).
Command: TypeAlias = Callable[[argparse.Namespace], int]


def add_command(
    sub: argparse._SubParsersAction,
    name: str,
    func: Command,
    help: str,
    *,
    description: str,
    epilog: str,
) -> argparse.ArgumentParser:
    """Add the command ``name``, with the help layout of every command, to run ``func``.

    Parameters
    ----------
    sub : argparse._SubParsersAction
        The subcommands of the ``symrv`` parser (:func:`symrv.cli.build_parser`).
    name : str
        The command (``symrv NAME``).
    func : Command
        What runs it: the ``func`` of its parsed options.
    help : str
        Its line in ``symrv --help``.
    description : str
        What ``symrv NAME --help`` says first (wrapped at spaces, :class:`Formatter`).
    epilog : str
        What ``symrv NAME --help`` says last: an example.

    Returns
    -------
    argparse.ArgumentParser
        The command's parser, for its options.

    Examples
    --------
    >>> import argparse
    >>> sub = argparse.ArgumentParser(prog="symrv").add_subparsers(dest="command")
    >>> p = add_command(sub, "hello", lambda args: 0, "say hello", description="Say hello.",
    ...                 epilog="example: symrv hello")
    >>> args = p.parse_args([])
    >>> p.prog, args.func(args)
    ('symrv hello', 0)
    """
    p = sub.add_parser(
        name, formatter_class=Formatter, help=help, description=description, epilog=epilog
    )
    p.set_defaults(func=func)
    return p


def json_option(p: argparse.ArgumentParser, help: str = "print one JSON document") -> None:
    """Add ``--json``: the command prints one JSON document instead of its text.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    help : str, optional
        Its help, when ``--json`` goes with another option.
    """
    p.add_argument("--json", action="store_true", help=help)


def _dpi(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        value = float("nan")
    if not 10 <= value <= 2400:
        raise argparse.ArgumentTypeError(f"{text!r}: expected a resolution from 10 to 2400 dpi")
    return value


def plot_options(p: argparse.ArgumentParser, what: str, *, units: bool = False) -> None:
    """Add ``--plot FILE`` (the format follows the suffix), ``--dpi`` and, if asked, ``--units``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.
    what : str
        What the figure shows, for the help.
    units : bool, optional
        Add ``--units si|imperial``, the unit system of a figure with
        dimensional axes (:mod:`symrv.plotting.units`).
    """
    p.add_argument(
        "--plot", metavar="FILE", help=f"write a figure of {what} (.png, .pdf or .svg by suffix)"
    )
    p.add_argument(
        "--dpi",
        type=_dpi,
        metavar="DPI",
        help="resolution of a PNG figure, dots per inch (default 120)",
    )
    if units:
        p.add_argument(
            "--units",
            **one_of(
                ("si", "imperial"), "unit system of the figure (imperial: ft, kft, ft/s, psf)"
            ),
        )


def one_of(choices: Sequence[str], what: str) -> dict[str, Any]:
    """The keywords of an option taking one of ``choices``, the first by default (in its help).

    Parameters
    ----------
    choices : sequence of str
        The option's values, the default first.
    what : str
        What it chooses; the help is ``"WHAT (default CHOICE)"``.

    Returns
    -------
    dict
        ``default``, ``choices`` and ``help``, for :meth:`argparse.ArgumentParser.add_argument`.

    Examples
    --------
    >>> one_of(("full", "frozen"), "trajectory mode")
    {'default': 'full', 'choices': ['full', 'frozen'], 'help': 'trajectory mode (default full)'}
    """
    return {
        "default": choices[0],
        "choices": list(choices),
        "help": f"{what} (default {choices[0]})",
    }


def output_path(path: str | None, option: str) -> None:
    """Check before any work that ``path`` can be written (its directory exists and takes a file).

    Parameters
    ----------
    path : str or None
        The file named by the option; nothing is checked when empty or ``None``.
    option : str
        The option, for the message (e.g. ``"--csv"``).

    Raises
    ------
    ValueError
        Naming the option and the path, with the reason.

    Examples
    --------
    >>> output_path(None, "--csv")
    >>> output_path("/", "--csv")
    Traceback (most recent call last):
    ValueError: --csv /: is a directory; expected a file name
    """
    if not path:
        return
    dest = Path(path)
    if dest.is_dir():
        raise ValueError(f"{option} {path}: is a directory; expected a file name")
    parent = dest.parent if str(dest.parent) else Path(".")
    if not parent.is_dir():
        raise ValueError(f"{option} {path}: the directory {parent} does not exist")
    try:  # the only reliable test (permissions, read-only or virtual file systems, root)
        with tempfile.NamedTemporaryFile(dir=parent, prefix=".symrv-probe-"):
            pass
    except OSError as exc:
        raise ValueError(
            f"{option} {path}: cannot write in {parent} ({exc.strerror or exc})"
        ) from None


def quantity(text: str, kind: str, option: str) -> float:
    """A command-line quantity: a plain number (SI) or ``"number unit"``.

    Parameters
    ----------
    text : str
        The option's value.
    kind : str
        Kind of :func:`symrv.config.parse_quantity` (``"length"``, ``"speed"``, ...).
    option : str
        The option, for the message.

    Returns
    -------
    float
        The value in SI units.

    Raises
    ------
    ValueError
        Naming the option and the value, with what was expected.

    Examples
    --------
    >>> quantity("18.85", "angular_rate", "--roll-rate")
    18.85
    """
    try:
        return float(text)
    except ValueError:
        pass
    try:
        return config.parse_quantity(text, kind)
    except ValueError as exc:
        raise ValueError(f"{option} {text!r}: expected {exc}") from None


def condition_options(p: argparse.ArgumentParser) -> None:
    """Add the vehicle and frozen-flight-condition options of ``stability`` and ``trim``.

    Parameters
    ----------
    p : argparse.ArgumentParser
        The command's parser.

    Examples
    --------
    >>> import argparse
    >>> p = argparse.ArgumentParser()
    >>> condition_options(p)
    >>> p.parse_args(["rvrtv", "--velocity", "6000", "--roll-rate", "3"]).atmosphere
    'us1976'
    """
    p.add_argument("vehicle", help="catalogue name (symrv vehicles) or TOML file")
    p.add_argument(
        "--altitude",
        help="altitude (m or e.g. '30 km', '98000 ft'); "
        "not needed with a constant-density --atmosphere",
    )
    p.add_argument("--velocity", required=True, help="speed (m/s or e.g. '21600 ft/s')")
    p.add_argument(
        "--roll-rate",
        required=True,
        help="roll rate p (rad/s or e.g. '3 revolution/s', '1080 deg/s')",
    )
    p.add_argument(
        "--atmosphere",
        default="us1976",
        metavar="MODEL|DENSITY",
        help="us1976 (default), exponential, or a constant density "
        "(kg/m³ or e.g. '0.0027 slug/ft**3')",
    )
    json_option(p)


def condition(args: argparse.Namespace) -> tuple[Any, dict[str, Any]]:
    """The frozen flight condition of ``--altitude/--velocity/--roll-rate/--atmosphere``.

    Parameters
    ----------
    args : argparse.Namespace
        Parsed options (see :func:`condition_options`).

    Returns
    -------
    tuple of (symrv.model.FlightCondition, dict)
        The condition and what is printed about it (altitude, atmosphere, density,
        velocity, roll rate, dynamic pressure).

    Raises
    ------
    ValueError
        A bad quantity, or no altitude with an atmosphere model.

    Examples
    --------
    >>> import argparse
    >>> args = argparse.Namespace(velocity="6000", roll_rate="3", altitude=None,
    ...                           atmosphere="0.02")
    >>> condition(args)[1]["dynamic_pressure"]
    360000.0
    """
    velocity = quantity(args.velocity, "speed", "--velocity")
    roll_rate = quantity(args.roll_rate, "angular_rate", "--roll-rate")
    altitude = None if args.altitude is None else quantity(args.altitude, "length", "--altitude")
    if args.atmosphere in ATMOSPHERES:
        if altitude is None:
            raise ValueError(
                f"--altitude is required with --atmosphere {args.atmosphere} "
                "(or give a constant density as --atmosphere)"
            )
        flight = model.FlightCondition.from_altitude(
            altitude, velocity, roll_rate, atmosphere=args.atmosphere
        )
        atmosphere = args.atmosphere
    else:
        density = quantity(args.atmosphere, "density", "--atmosphere")
        flight = model.FlightCondition(velocity=velocity, density=density, roll_rate=roll_rate)
        atmosphere = "constant density"
    info = {
        "altitude": altitude,
        "atmosphere": atmosphere,
        "density": flight.density,
        "velocity": flight.velocity,
        "roll_rate": flight.roll_rate,
        "dynamic_pressure": flight.dynamic_pressure,
    }
    return flight, info


def condition_line(name: str, info: dict[str, Any]) -> str:
    """One line naming the vehicle and its flight condition (``info`` of :func:`condition`).

    Parameters
    ----------
    name : str
        The vehicle.
    info : dict
        The second item of :func:`condition`.

    Returns
    -------
    str
        E.g. ``"rvrtv at h = 30 km, ρ = … kg/m³ (us1976), V = … m/s, p = … rad/s, q' = … Pa"``.

    Examples
    --------
    >>> info = {"altitude": None, "density": 0.02, "atmosphere": "constant density",
    ...         "velocity": 6000.0, "roll_rate": 3.0, "dynamic_pressure": 360000.0}
    >>> condition_line("rvrtv", info)
    "rvrtv at ρ = 0.02 kg/m³ (constant density), V = 6000 m/s, p = 3 rad/s, q' = 360000 Pa"
    """
    where = "" if info["altitude"] is None else f"h = {info['altitude'] / 1000:.6g} km, "
    return (
        f"{name} at {where}ρ = {info['density']:.6g} kg/m³ ({info['atmosphere']}), "
        f"V = {info['velocity']:.6g} m/s, p = {info['roll_rate']:.6g} rad/s, "
        f"q' = {info['dynamic_pressure']:.6g} Pa"
    )


def show_warning(message, category, filename, lineno, file=None, line=None) -> None:
    """Print a warning as one ``symrv: warning: …`` line (no source line, no category path).

    Parameters
    ----------
    message, category, filename, lineno, file, line
        As :func:`warnings.showwarning` receives them; only ``message`` is printed.
    """
    print(f"symrv: warning: {message}", file=sys.stderr)


def show_progress(args: argparse.Namespace) -> bool:
    """Show the stages of a cold derivation on standard error (a terminal, or ``--progress``).

    Parameters
    ----------
    args : argparse.Namespace
        Parsed options with ``progress`` and ``quiet``.

    Returns
    -------
    bool
        Whether the stages are shown (a log handler on ``symrv.cache`` was added).
    """
    show = args.progress or (not args.quiet and sys.stderr.isatty())
    if not show:
        return False
    handler = logging.StreamHandler(sys.stderr)
    handler.setFormatter(logging.Formatter("symrv: %(message)s"))
    log = logging.getLogger("symrv.cache")
    log.addHandler(handler)
    log.setLevel(logging.INFO)
    return True
