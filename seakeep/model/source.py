"""TOML documents that remember where each key was written.

``tomllib`` gives a plain dict with no positions, so semantic errors (a negative beam, a ragged
row) could not name a line. :func:`key_lines` scans the text once and maps every key path, and
every element of a multi-line array, to its line; :class:`Source` bundles the parsed document
with that map so validation code can say ``hull.toml:12: offsets.half_breadths[3]: ...``.
"""

from __future__ import annotations

import hashlib
import re
import tomllib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from seakeep.errors import InputError

Path_ = tuple[str | int, ...]

_TOML_POS = re.compile(r"\(at line (\d+), column (\d+)\)")
_TABLE = re.compile(r"^\s*\[\s*([^\[\]]+?)\s*\]\s*$")
_ARRAY_TABLE = re.compile(r"^\s*\[\[\s*([^\[\]]+?)\s*\]\]\s*$")
_KEY = re.compile(r"^\s*([A-Za-z0-9_\-\"'. ]+?)\s*=\s*(.*)$")


def format_path(path: Path_) -> str:
    """``("offsets", "half_breadths", 3)`` -> ``offsets.half_breadths[3]``."""
    out = ""
    for part in path:
        if isinstance(part, int):
            out += f"[{part}]"
        else:
            out += ("." if out else "") + part
    return out


def _split_key(text: str) -> list[str]:
    return [p.strip().strip("\"'") for p in text.split(".")]


def _strip_comment(line: str) -> str:
    quote = None
    for i, ch in enumerate(line):
        if quote:
            if ch == quote:
                quote = None
        elif ch in "\"'":
            quote = ch
        elif ch == "#":
            return line[:i]
    return line


class _ValueScanner:
    """Follows brackets across lines and records where each array element starts."""

    def __init__(self, lines: dict[Path_, int]) -> None:
        self.lines = lines
        # [path (None in an inline table), element index, expecting element]
        self.stack: list[list[Any]] = []

    @property
    def active(self) -> bool:
        return bool(self.stack)

    def feed(self, text: str, lineno: int, path: Path_ | None = None) -> None:
        quote = None
        for ch in text:
            if quote:
                if ch == quote:
                    quote = None
                continue
            if self.stack and self.stack[-1][2] and not ch.isspace() and ch not in "]},":
                top = self.stack[-1]
                top[2] = False
                self.lines.setdefault((*top[0], top[1]), lineno)
            if ch in "\"'":
                quote = ch
            elif ch == "[":
                if self.stack:
                    top = self.stack[-1]
                    self.stack.append([(*top[0], top[1]), 0, True])
                elif path is not None:
                    self.stack.append([path, 0, True])
            elif ch == "{":
                self.stack.append([None, 0, False]) if self.stack else None
            elif ch in "]}":
                if self.stack:
                    self.stack.pop()
            elif ch == "," and self.stack and self.stack[-1][0] is not None:
                self.stack[-1][1] += 1
                self.stack[-1][2] = True


def key_lines(text: str) -> dict[Path_, int]:
    """Map key paths (and array elements) to 1-based line numbers."""
    lines: dict[Path_, int] = {}
    prefix: Path_ = ()
    counters: dict[Path_, int] = {}
    scanner = _ValueScanner(lines)
    for lineno, raw in enumerate(text.splitlines(), start=1):
        line = _strip_comment(raw)
        if scanner.active:
            scanner.feed(line, lineno)
            continue
        if m := _ARRAY_TABLE.match(line):
            base = tuple(_split_key(m.group(1)))
            index = counters.get(base, -1) + 1
            counters[base] = index
            prefix = (*base, index)
            lines.setdefault(base, lineno)
            lines[prefix] = lineno
        elif m := _TABLE.match(line):
            prefix = tuple(_split_key(m.group(1)))
            lines.setdefault(prefix, lineno)
        elif m := _KEY.match(line):
            path = (*prefix, *_split_key(m.group(1)))
            lines[path] = lineno
            scanner.feed(m.group(2), lineno, path)
    return lines


@dataclass(frozen=True)
class Source:
    """A parsed TOML file with its text, digest and key -> line map."""

    path: Path
    text: str
    data: dict[str, Any]  # as tomllib parses it
    lines: dict[Path_, int] = field(repr=False)

    @property
    def sha256(self) -> str:
        return hashlib.sha256(self.text.encode()).hexdigest()

    def line_of(self, path: Path_) -> int | None:
        """The line of ``path`` or of its nearest ancestor that has one."""
        for cut in range(len(path), 0, -1):
            if path[:cut] in self.lines:
                return self.lines[path[:cut]]
        return None

    def error(self, path: Path_, message: str) -> InputError:
        return InputError(
            message, file=self.path, key=format_path(path) or None, line=self.line_of(path)
        )

    def warning(self, path: Path_, message: str) -> str:
        """A warning's text about ``path``, located as an error is: ``file:line: key: ...``."""
        return str(self.error(path, message))


def load_toml(path: str | Path) -> Source:
    """Read and parse a TOML file; syntax errors become :class:`InputError` with the line."""
    path = Path(path)
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise InputError("file not found", file=path) from None
    except OSError as exc:
        raise InputError(f"cannot read file ({exc.strerror})", file=path) from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise InputError(f"not UTF-8 text (byte {exc.start})", file=path) from None
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as exc:
        message = str(exc)
        m = _TOML_POS.search(message)
        line = int(m.group(1)) if m else None
        detail = _TOML_POS.sub("", message).strip()
        raise InputError(f"malformed TOML: {detail}", file=path, line=line) from None
    return Source(path=path, text=text, data=data, lines=key_lines(text))
