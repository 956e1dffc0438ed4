"""Ways to damage a TOML input file, as a hostile or careless user would.

Each generator takes the file's text and a seeded ``random.Random`` and returns a
:class:`Damage`: the new content (text or bytes), a class for the campaign's table and, where
the damage sits on one line, that line (1-based), so a test can ask the message to name it.
"""

from __future__ import annotations

import random
import re
from collections.abc import Callable
from dataclasses import dataclass

KEY_LINE = re.compile(r"^(\s*)([A-Za-z0-9_\-\"'.]+)(\s*=\s*)(.*)$")
NUMBER = re.compile(r"(?<![\w.\"])[-+]?\d+(?:\.\d+)?(?:[eE][-+]?\d+)?(?![\w.\"])")

TYPE_SWAPS = ['"ten"', "true", "[1, 2]", "{ a = 1 }", "1979-05-27", "[]", '""', "[[1], [2, 3]]"]
BAD_NUMBERS = [
    "nan",
    "inf",
    "-inf",
    "1e308",
    "-1e308",
    "1e-308",
    "0",
    "0.0",
    "-1",
    "-0.0",
    "1e9",
    "-1e9",
    "1e-9",
    "1e300",
    "9223372036854775807",
    "-9223372036854775808",
    "1e30",
    "12345678901234567890",
]
ODD_TEXT = [
    "\\u200b",
    "\\u202e",
    "😀",
    "e\\u0301",
    "[bold red]red[/]",
    "[link=file:///x]l[/link]",
    "\\u001b[31mred\\u001b[0m",
    "\\u0007",
    ":100:",
    ":smile:",
    "\\u0000",
    "\\t",
    "é" * 300,
]


@dataclass(frozen=True)
class Damage:
    kind: str  # the row of the campaign's table
    content: str | bytes
    line: int | None = None  # 1-based line of the damage, when it sits on one


def _code(line: str) -> str:
    return line.split("#", 1)[0]


def _key_lines(lines: list[str]) -> list[int]:
    return [i for i, line in enumerate(lines) if KEY_LINE.match(_code(line))]


def _join(lines: list[str]) -> str:
    return "\n".join(lines) + "\n"


def type_swap(text: str, rng: random.Random) -> Damage:
    lines = text.splitlines()
    i = rng.choice(_key_lines(lines))
    m = KEY_LINE.match(_code(lines[i]))
    assert m
    lines[i] = m.group(1) + m.group(2) + m.group(3) + rng.choice(TYPE_SWAPS)
    return Damage("type swaps", _join(lines), i + 1)


def bad_number(text: str, rng: random.Random) -> Damage:
    lines = text.splitlines()
    spots = [(i, m) for i, line in enumerate(lines) for m in NUMBER.finditer(_code(line))]
    i, m = rng.choice(spots)
    lines[i] = lines[i][: m.start()] + rng.choice(BAD_NUMBERS) + lines[i][m.end() :]
    return Damage("numbers", _join(lines), i + 1)


def missing_key(text: str, rng: random.Random) -> Damage:
    lines = text.splitlines()
    i = rng.choice(_key_lines(lines))
    if "[" in lines[i] and "]" not in lines[i]:  # a multi-line array: drop its first line only
        return Damage("missing keys", _join(lines[:i] + lines[i + 1 :]))
    return Damage("missing keys", _join(lines[:i] + lines[i + 1 :]))


def unknown_key(text: str, rng: random.Random) -> Damage:
    lines = text.splitlines()
    i = rng.choice([j for j, line in enumerate(lines) if line.strip().startswith("[")] or [0])
    key = rng.choice(["bogus", "draugth", "Lpp", '"na\u200bme"', '"x y"', "lpp_"])
    lines.insert(i + 1, f"{key} = 1.0")
    return Damage("unknown/duplicate keys", _join(lines), i + 2)


def duplicate_key(text: str, rng: random.Random) -> Damage:
    lines = text.splitlines()
    single = [i for i in _key_lines(lines) if "[" not in lines[i] or "]" in lines[i]]
    i = rng.choice(single)
    lines.insert(i + 1, lines[i])
    return Damage("unknown/duplicate keys", _join(lines), i + 2)


def ragged(text: str, rng: random.Random) -> Damage:
    lines = text.splitlines()
    rows = [i for i, line in enumerate(lines) if re.search(r"\[\s*[-\d.]+\s*,", _code(line))]
    if not rows:
        return bad_number(text, rng)
    i = rng.choice(rows)
    numbers = list(NUMBER.finditer(_code(lines[i])))
    m = rng.choice(numbers)
    line = lines[i]
    tail = line[m.end() :]
    tail = tail[1:] if tail.startswith(",") else tail
    lines[i] = line[: m.start()] + tail.lstrip() if len(numbers) > 1 else line
    if rng.random() < 0.3:  # or one value too many
        lines[i] = line.replace("[", "[0.5, ", 1)
    return Damage("ragged arrays", _join(lines), i + 1)


def odd_text(text: str, rng: random.Random) -> Damage:
    """Unicode, markup and escape sequences in strings; invisible characters in keys."""
    lines = text.splitlines()
    strings = [i for i, line in enumerate(lines) if '"' in _code(line) and "=" in line]
    if strings and rng.random() < 0.7:
        i = rng.choice(strings)
        j = lines[i].index('"') + 1
        lines[i] = lines[i][:j] + rng.choice(ODD_TEXT) + lines[i][j:]
    else:
        i = rng.choice(_key_lines(lines))
        m = KEY_LINE.match(_code(lines[i]))
        assert m
        key = m.group(2).strip('"')
        odd = rng.choice(["\u200b", "\u00a0", "\u2060", "\ufeff", "é", "\u0130"])
        lines[i] = m.group(1) + f'"{key}{odd}"' + m.group(3) + m.group(4)
    return Damage("unicode", _join(lines), i + 1)


def garbage(text: str, rng: random.Random) -> Damage:
    raw = bytearray(text.encode())
    for _ in range(rng.randint(1, 8)):
        pos = rng.randrange(len(raw))
        raw[pos : pos + rng.randint(0, 4)] = bytes(
            rng.randrange(256) for _ in range(rng.randint(1, 6))
        )
    if rng.random() < 0.2:
        raw = bytearray(b"\xff\xfe") + raw
    return Damage("binary garbage", bytes(raw))


def truncation(text: str, rng: random.Random) -> Damage:
    raw = text.encode()
    return Damage("truncation", raw[: rng.randrange(len(raw))])


def bomb(text: str, rng: random.Random) -> Damage:
    """TOML that costs the parser: deep nesting, deep dotted keys, a very large file."""
    pick = rng.randrange(5)
    if pick == 0:
        depth = rng.choice([100, 1000, 5000])
        return Damage("TOML bombs", text + f"bomb = {'[' * depth}1{']' * depth}\n")
    if pick == 1:
        depth = rng.choice([100, 10_000, 100_000])
        return Damage("TOML bombs", text + ".".join(["a"] * depth) + " = 1\n")
    if pick == 2:
        depth = rng.choice([100, 1000])
        return Damage("TOML bombs", text + "bomb = " + "{ a = " * depth + "1" + " }" * depth + "\n")
    if pick == 3:
        return Damage("TOML bombs", text + "".join(f"k{i} = {i}\n" for i in range(800_000)))
    return Damage("TOML bombs", text + 'blob = "' + "x" * 20_000_000 + '"\n')


def huge_grid(text: str, rng: random.Random) -> Damage:
    """Grids far beyond a sensible job: 100000 frequencies, 401 strips x 2000 grid points."""
    lines = text.splitlines()
    pick = rng.randrange(4)
    if pick == 0 and any(line.startswith("omega") or "wavelength_ratio" in line for line in lines):
        lines = [
            (line.split("=")[0] + "= { start = 0.2, stop = 3.0, num = 100000 }")
            if line.startswith(("omega", "wavelength_ratio"))
            else line
            for line in lines
        ]
    elif pick == 1 and "[sections]" in lines:
        lines = [line for line in lines if not line.startswith(("stations", "grid_points"))]
        i = lines.index("[sections]")
        lines[i + 1 : i + 1] = ["stations = 401", "grid_points = 2000"]
    elif pick == 2 and "[rao]" in lines:
        lines = [line for line in lines if not line.startswith(("froude", "headings"))]
        i = lines.index("[rao]")
        froude = ", ".join(f"{0.3 * k / 999:.5f}" for k in range(1000))
        lines[i + 1 : i + 1] = [
            f"froude = [{froude}]",
            "headings = [" + ", ".join(str(h) for h in range(0, 361, 2)) + "]",
        ]
    else:
        lines.append("[hydrostatics]" if "[hydrostatics]" not in lines else "")
        lines.append("draughts = { start = 0.01, stop = 1.0, num = 100000 }")
    return Damage("huge grids", _join(lines))


TOML_DAMAGE: dict[str, Callable[[str, random.Random], Damage]] = {
    "type_swap": type_swap,
    "bad_number": bad_number,
    "missing_key": missing_key,
    "unknown_key": unknown_key,
    "duplicate_key": duplicate_key,
    "ragged": ragged,
    "odd_text": odd_text,
    "garbage": garbage,
    "truncation": truncation,
    "bomb": bomb,
    "huge_grid": huge_grid,
}
# How often each is drawn in a campaign (the cheap, common mistakes most).
WEIGHTS = {
    "type_swap": 12,
    "bad_number": 25,
    "missing_key": 10,
    "unknown_key": 6,
    "duplicate_key": 4,
    "ragged": 6,
    "odd_text": 8,
    "garbage": 8,
    "truncation": 6,
    "bomb": 2,
    "huge_grid": 2,
}
