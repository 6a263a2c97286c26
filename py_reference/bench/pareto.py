"""The Pareto front of (time, error): a point is on it when no other point is at least as
fast and at least as accurate, and strictly better in one of the two."""

from __future__ import annotations


def pareto_front(points: list[tuple[float, float]]) -> list[int]:
    """Indices of the points (time, error) on the front, fastest first."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best_error = [], float("inf")
    for i in order:
        error = points[i][1]
        if error < best_error:
            # Equal times: the sort put the more accurate first, so this one is dominated
            # unless it is strictly more accurate than everything at least as fast.
            front.append(i)
            best_error = error
    return front
