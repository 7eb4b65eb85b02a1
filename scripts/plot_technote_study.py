#!/usr/bin/python3
"""Plots of `swarmprop study technote --output DIR` (docs/technote_study.md).

Usage: /usr/bin/python3 scripts/plot_technote_study.py DIR

Reads DIR/accuracy.csv and DIR/population.csv and writes into DIR:
  fig1_rk_polynomial.png  Figure 1 of the technote: |mean SMA drift| (top) and
                          SMA standard deviation (bottom) of the technote orbit
                          vs step, polynomial and Runge-Kutta methods.
  fig2_symplectic.png     Figure 2: SMA (top) and perigee (bottom) standard
                          deviation, SY2..SY8 solid, RK2/4/6/8 dashed.
  population.png          the same two quantities over the whole population.
  work_precision.png      final position error and SMA std vs measured cost
                          per object and orbit (not in the technote).
Needs Debian's python3-matplotlib (cmake/setup.sh installs it); the python3
first on PATH may not have it, hence /usr/bin/python3.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402

MU_EARTH_KM3 = 398600.4418  # km^3/s^2, constants::mu_earth
SMA_KM = 6588.12  # the technote orbit
PERIOD_S = 2.0 * math.pi * math.sqrt(SMA_KM**3 / MU_EARTH_KM3)
TECHNOTE_FLOOR_KM = 5e-3  # the technote's noise floor (Section 6)
THRESHOLD_KM = 1e-3  # the criterion

POLYNOMIAL = ["ls", "ld", "q"]
RUNGE_KUTTA = ["euler", "rk2a", "rk2b", "rk3", "rk4", "rk5", "rk6", "rk7", "rk8"]
SYMPLECTIC_PAIRS = [("sy2", "rk2b"), ("sy4", "rk4"), ("sy6", "rk6"), ("sy8", "rk8")]


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    by_method = {}
    for r in rows:
        for k, v in r.items():
            if k != "method":
                r[k] = float(v)
        by_method.setdefault(r["method"], []).append(r)
    for runs in by_method.values():
        runs.sort(key=lambda r: r["step_s"])
    return by_method


def colours(names):
    cmap = plt.get_cmap("tab20")
    return {n: cmap(i % 20) for i, n in enumerate(names)}


def loglog(ax, xs, ys, **style):
    """Plots only finite, positive points (nan = orbit lost)."""
    pts = [(x, y) for x, y in zip(xs, ys) if y == y and y > 0]
    if pts:
        ax.loglog([p[0] for p in pts], [p[1] for p in pts], **style)


def signed_drift(ax, xs, ds, colour, label, style="-"):
    """|drift| on log axes; negative drifts as open markers, positive filled,
    so that a zero crossing shows as a change of marker."""
    loglog(ax, xs, [abs(d) for d in ds], color=colour, linestyle=style, label=label)
    for x, d in zip(xs, ds):
        if d == d and d != 0:
            ax.loglog([x], [abs(d)], marker="o", markersize=3.5, color=colour,
                      markerfacecolor=colour if d > 0 else "white", linestyle="none")


def finish(ax, ylabel, lines=()):
    for y, text in lines:
        ax.axhline(y, color="grey", linewidth=0.8, linestyle=":")
        ax.text(ax.get_xlim()[0] * 1.05, y * 1.15, text, fontsize=7, color="grey")
    ax.set_ylabel(ylabel)
    ax.grid(True, which="major", alpha=0.3)


def save(fig, out, name):
    fig.tight_layout()
    fig.savefig(os.path.join(out, name), dpi=110)
    plt.close(fig)


def figure1(acc, pop, out):
    methods = [m for m in POLYNOMIAL + RUNGE_KUTTA if m in acc]
    c = colours(methods)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 9), sharex=True)
    for m in methods:
        style = "--" if m in POLYNOMIAL else "-"
        xs = [r["step_s"] for r in pop[m]]
        signed_drift(top, xs, [r["single_sma_drift_km"] for r in pop[m]], c[m], m, style)
        loglog(bottom, [r["step_s"] for r in acc[m]], [r["sma_std_km"] for r in acc[m]],
               color=c[m], linestyle=style, marker=".", label=m)
    top.set_title("Technote orbit (lane 0), 10 days, Earth+Moon+Sun: SMA vs step")
    finish(top, "|mean SMA drift| vs reference (km)\nfilled: drift > 0, open: < 0")
    finish(bottom, "SMA standard deviation (km)",
           [(TECHNOTE_FLOOR_KM, "technote floor 5e-3 km"), (THRESHOLD_KM, "1e-3 km")])
    top.legend(fontsize=7, ncol=3)
    bottom.set_xlabel("step (s)")
    save(fig, out, "fig1_rk_polynomial.png")


def figure2(acc, out):
    pairs = [(s, r) for s, r in SYMPLECTIC_PAIRS if s in acc and r in acc]
    cmap = plt.get_cmap("tab10")
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(8, 9), sharex=True)
    for i, (sy, rk) in enumerate(pairs):
        for m, style in ((sy, "-"), (rk, "--")):
            xs = [r["step_s"] for r in acc[m]]
            loglog(top, xs, [r["sma_std_km"] for r in acc[m]], color=cmap(i), linestyle=style,
                   marker=".", label=m)
            loglog(bottom, xs, [r["pea_std_km"] for r in acc[m]], color=cmap(i), linestyle=style,
                   marker=".", label=m)
    top.set_title("Technote orbit: symplectic (solid) against Runge-Kutta (dashed)")
    finish(top, "SMA standard deviation (km)", [(TECHNOTE_FLOOR_KM, "technote floor 5e-3 km")])
    finish(bottom, "perigee altitude standard deviation (km)")
    bottom.set_xlabel("step (s)")
    top.legend(fontsize=8, ncol=4)
    save(fig, out, "fig2_symplectic.png")


def style_of(m):
    return ":" if m.startswith("sy") else ("--" if m in POLYNOMIAL else "-")


def panels(pop, shape, xys, figsize):
    """Every method of `pop` on len(xys) log-log panels; xys map a method's runs to (xs, ys)."""
    methods = [m for m in POLYNOMIAL + RUNGE_KUTTA + [s for s, _ in SYMPLECTIC_PAIRS] if m in pop]
    c = colours(methods)
    fig, axes = plt.subplots(*shape, figsize=figsize, squeeze=False)
    axes = axes.flatten()
    for m in methods:
        for ax, xy in zip(axes, xys):
            xs, ys = xy(pop[m])
            loglog(ax, xs, ys, color=c[m], linestyle=style_of(m), marker=".", label=m)
    return fig, axes


def population_figure(pop, out):
    lanes = int(next(iter(pop.values()))[0]["lanes"])
    steps = lambda runs: [r["step_s"] for r in runs]  # noqa: E731
    fig, (top, bottom) = panels(
        pop, (2, 1), [lambda runs: (steps(runs), [r["sma_std_mean_km"] for r in runs]),
                      lambda runs: (steps(runs), [r["sma_abs_drift_median_km"] for r in runs])], (8, 9))
    top.set_title(f"Population of {lanes} orbits: SMA statistics vs step")
    finish(top, "mean over lanes of the SMA std (km)", [(THRESHOLD_KM, "1e-3 km")])
    finish(bottom, "median over lanes of |SMA drift| (km)")
    top.legend(fontsize=7, ncol=4)
    bottom.set_xlabel("step (s)")
    save(fig, out, "population.png")


def work_precision(pop, out):
    """Top row: against the measured time (ns per object-step from the runs x
    steps per orbit); bottom row: against force evaluations per orbit, which
    does not depend on the machine's load."""
    ns = lambda runs: [r["ns_per_object_step"] * PERIOD_S / r["step_s"] for r in runs]  # noqa: E731
    evals = lambda runs: [r["evals_per_step"] * PERIOD_S / r["step_s"] for r in runs]  # noqa: E731
    error = lambda runs: [r["pos_err_median_km"] for r in runs]  # noqa: E731
    sma = lambda runs: [r["sma_std_mean_km"] for r in runs]  # noqa: E731
    fig, axes = panels(pop, (2, 2), [lambda r: (ns(r), error(r)), lambda r: (ns(r), sma(r)),
                                     lambda r: (evals(r), error(r)), lambda r: (evals(r), sma(r))], (13, 11))
    axes[0].set_title("Position error after 10 days (median over lanes)")
    axes[1].set_title("SMA standard deviation (mean over lanes)")
    for k, ax in enumerate(axes):
        finish(ax, "km", [(THRESHOLD_KM, "1e-3 km")] if k % 2 else ())
        ax.set_xlabel("measured ns per object per orbit (1 thread, AVX-512)" if k < 2
                      else "force evaluations per object per orbit")
    axes[0].legend(fontsize=7, ncol=3)
    save(fig, out, "work_precision.png")


def main(argv):
    if len(argv) != 2:
        sys.exit(__doc__)
    d = argv[1]
    acc = read(os.path.join(d, "accuracy.csv"))
    pop = read(os.path.join(d, "population.csv"))
    figure1(acc, pop, d)
    figure2(acc, d)
    population_figure(pop, d)
    work_precision(pop, d)
    print("wrote", ", ".join(os.path.join(d, f) for f in
                             ("fig1_rk_polynomial.png", "fig2_symplectic.png", "population.png",
                              "work_precision.png")))


if __name__ == "__main__":
    main(sys.argv)
