"""Every physical option of every command states its SI unit and an example in one style.

The style is ``(SI-unit or e.g. 'EXAMPLE')``; the example must be read by the
unit parser as the kind of that SI unit, so that a user who copies it gets what
the help promises.
"""

from __future__ import annotations

import argparse
import re

from symrv.cli import build_parser
from symrv.units import UNIT_KINDS, parse_quantity

#: Options that take a physical quantity, wherever a command has them.
PHYSICAL = {
    "--altitude",
    "--velocity",
    "--roll-rate",
    "--pitch-rate",
    "--yaw-rate",
    "--gamma",
    "--alpha",
    "--beta",
    "--t-end",
}
STYLE = re.compile(r"\((?P<unit>[^ ()]+) or e\.g\. '(?P<example>[^']+)'")


def _commands() -> dict[str, argparse.ArgumentParser]:
    parser = build_parser()
    (sub,) = [a for a in parser._actions if isinstance(a, argparse._SubParsersAction)]
    return dict(sub.choices)


def test_physical_options_state_unit_and_example_in_one_style():
    seen, wrong = 0, []
    for name, command in _commands().items():
        for action in command._actions:
            if not PHYSICAL.intersection(action.option_strings):
                continue
            seen += 1
            match = STYLE.search(action.help or "")
            where = f"symrv {name} {action.option_strings[0]}: {action.help!r}"
            if match is None or match["unit"] not in UNIT_KINDS:
                wrong.append(where)
                continue
            kind = UNIT_KINDS[match["unit"]]
            try:
                parse_quantity(match["example"], kind)
            except ValueError as exc:
                wrong.append(f"{where}: the example is no {kind}: {exc}")
    assert seen >= 12, seen  # simulate's nine, and the flight condition of the others
    assert not wrong, "\n".join(wrong)
