"""README.md's parameter table says what the library has: one row per model parameter and no other,
each with the library's unit, its default at R = 1 cm (to the digits the row shows) and its range."""

import decimal
import pathlib
import re
import struct

import sandwater as sw

README = pathlib.Path(__file__).resolve().parents[2] / "README.md"
HEADER = "| name | unit | default | range | meaning |"
# The README writes units with superscripts; the library with carets.
SUPERSCRIPTS = str.maketrans({"²": "^2", "³": "^3"})


def readme_rows():
    """The rows of the table under '## Parameters', as {name: (unit, default, range)} strings."""
    text = README.read_text(encoding="utf-8")
    assert "\n## Parameters\n" in text, "README.md has no '## Parameters' section"
    section = text.split("\n## Parameters\n", 1)[1].split("\n## ", 1)[0]
    lines = section.splitlines()
    assert HEADER in lines, f"the Parameters section of README.md has no table headed {HEADER!r}"
    start = lines.index(HEADER) + 2  # the header and its --- line
    rows = {}
    for line in lines[start:]:
        if not line.startswith("|"):
            break
        cells = [c.strip() for c in re.split(r"(?<!\\)\|", line)[1:-1]]  # \| inside a cell is text
        assert len(cells) == 5, f"a README row has {len(cells)} cells, not 5: {line}"
        name = cells[0].strip("`")
        assert name not in rows, f"README.md lists {name} twice"
        rows[name] = tuple(cells[1:4])
    assert rows, "the README's parameter table has no rows"
    return rows


def as_float32(value):
    return struct.unpack("f", struct.pack("f", value))[0]


def shown_right(written, value):
    """True when `written` is `value` rounded to the digits written (5000, 1.675, 0.0534, ...)."""
    digits = decimal.Decimal(written)
    half_step = decimal.Decimal(5).scaleb(digits.as_tuple().exponent - 1)  # half the last digit's unit
    return abs(decimal.Decimal(value) - digits) <= half_step * decimal.Decimal("1.000001")


def test_the_readme_lists_every_parameter_and_no_other():
    rows, info = readme_rows(), sw.param_info()
    missing, extra = sorted(set(info) - set(rows)), sorted(set(rows) - set(info))
    assert (missing, extra) == ([], []), (
        f"parameters missing from README.md's table: {missing}; rows that name no parameter: {extra}")


def test_each_readme_row_has_the_library_unit_default_and_range():
    rows, info, defaults = readme_rows(), sw.param_info(), sw.default_params(0.01)
    drift = []
    for name, (unit, default, allowed) in rows.items():
        if name not in info:
            continue  # the test above names it
        row = info[name]
        if unit.translate(SUPERSCRIPTS) != row["unit"]:
            drift.append(f"{name}: unit {unit!r} in README.md, {row['unit']!r} in the library")
        if not shown_right(default, defaults[name]):
            drift.append(f"{name}: default {default} in README.md, {defaults[name]:.6g} in the library (R = 1 cm)")
        bounds = re.fullmatch(r"\[([^,\]]+), ([^,\]]+)\]", allowed)
        if not bounds:
            drift.append(f"{name}: range {allowed!r} in README.md is not written [min, max]")
            continue
        lo, hi = (as_float32(float(b)) for b in bounds.groups())
        if (lo, hi) != (row["min"], row["max"]):
            drift.append(f"{name}: range [{bounds[1]}, {bounds[2]}] in README.md, "
                         f"[{row['min']:g}, {row['max']:g}] in the library")
    assert not drift, "README.md's parameter table has drifted from the library:\n  " + "\n  ".join(drift)
