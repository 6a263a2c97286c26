"""Whole-number sizes. An image at 1/divisor resolution has ceil(n / divisor) pixels a side,
so that its last pixel covers the full image's last ones (157x91 at quarter: 40x23); the
site sizes its targets the same way (outputSize in site/src/core/pass_graph.js)."""

from __future__ import annotations

from .errors import HarnessError


def ceil_div(n: int, d: int) -> int:
    return -(-n // d)


def reduced(size: tuple[int, int], divisor: int) -> tuple[int, int]:
    """(width, height) at 1/divisor resolution."""
    return ceil_div(size[0], divisor), ceil_div(size[1], divisor)


def parse_size(text: str, flag: str = "--size") -> tuple[int, int]:
    """A WIDTHxHEIGHT option, or one message saying what is wrong with it."""
    try:
        width, height = (int(part) for part in text.lower().split("x"))
    except ValueError:
        raise HarnessError(f"{flag} {text!r}: expected WIDTHxHEIGHT, e.g. 960x540") from None
    if width < 1 or height < 1:
        raise HarnessError(f"{flag} {text!r}: width and height must be at least 1")
    return width, height
