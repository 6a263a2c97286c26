"""The benchmark's error-against-time plot (error_vs_time.png), with the Pareto front."""

from __future__ import annotations

import io

from ..sizes import ceil_div
from .metrics import LOOKS_CONVERGED
from .targets import front_of, groups


def error_vs_time_png(results: dict) -> bytes:
    """The 99th percentile of HDR-FLIP against time, one panel per group, log-log; the
    converged-look bound as a line, filled markers for the cases that look converged
    (both FLIP bounds), the Pareto front of (time, FLIP p99) joined by a line. A run
    without FLIP (--no-flip) plots RMSE instead, with no bound and nothing filled."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    grouped = groups(results["records"])
    metric = "flip_p99" if any(r["flip_p99"] is not None for r in results["records"]) else "rmse"
    columns = len({(w, h) for (_, _, w, h) in grouped})
    rows = ceil_div(len(grouped), columns)
    fig, axes = plt.subplots(rows, columns, figsize=(6.8 * columns, 5.2 * rows), squeeze=False)
    for ax in axes.flat[len(grouped) :]:
        ax.set_visible(False)
    for ax, ((family, scene, width, height), records) in zip(axes.flat, grouped.items()):
        plotted = [r for r in records if r[metric] is not None and r[metric] > 0]  # a log axis
        methods = sorted({r["method"] for r in plotted})
        for k, method in enumerate(methods):
            mine = [r for r in plotted if r["method"] == method]
            colour = f"C{k % 10}"
            ax.scatter(
                [r["time_ms_median"] for r in mine],
                [r[metric] for r in mine],
                s=24,
                label=method,
                marker="os^vD<>p"[k % 8],
                edgecolors=colour,
                facecolors=[colour if r["looks_converged"] else "none" for r in mine],
            )
        front = front_of(plotted, metric)
        ax.plot(
            [r["time_ms_median"] for r in front],
            [r[metric] for r in front],
            color="black",
            lw=0.8,
            label="Pareto front",
        )
        if metric == "flip_p99":
            ax.axhline(LOOKS_CONVERGED["flip_p99"], color="grey", ls="--", lw=1, label="looks converged (p99 bound)")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("time per frame, ms (median)")
        ax.set_ylabel("HDR-FLIP, 99th percentile" if metric == "flip_p99" else "RMSE (of the peak); no FLIP measured")
        ax.set_title(f"{family}: {scene}, {width}x{height}")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=6, loc="best")
    fig.suptitle(f"{results['machine']['gl_renderer']}, {results['generated']}; filled: looks converged", fontsize=9)
    fig.tight_layout(rect=(0, 0, 1, 1 - 0.3 / fig.get_figheight()))  # room for the title above the panels
    buffer = io.BytesIO()
    fig.savefig(buffer, format="png", dpi=110)
    plt.close(fig)
    return buffer.getvalue()
