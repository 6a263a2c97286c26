"""Whole-number sizes. An image at 1/divisor resolution has ceil(n / divisor) pixels a side,
so that its last pixel covers the full image's last ones (157x91 at quarter: 40x23); the
site sizes its targets the same way (outputSize in site/src/core/pass_graph.js)."""

from __future__ import annotations


def ceil_div(n: int, d: int) -> int:
    return -(-n // d)


def reduced(size: tuple[int, int], divisor: int) -> tuple[int, int]:
    """(width, height) at 1/divisor resolution."""
    return ceil_div(size[0], divisor), ceil_div(size[1], divisor)
