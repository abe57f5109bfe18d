#!/usr/bin/env python3
"""Figures of vtisim runs and method comparison studies (matplotlib; the C++ side writes the data).

    plot_figures.py wheels RUN_DIR    RUN_DIR/wheels.csv -> RUN_DIR/fig_wheels.png
    plot_figures.py study STUDY_DIR   STUDY_DIR/figures.json (figure list, series CSVs, table.json)
                                      -> STUDY_DIR/<file>.png and .svg for every figure listed

vtisim runs this script (embedded in the binary) with python3; it needs python3-matplotlib.
Exit code 0 only when every figure was written.
"""
import csv
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display: files only
import matplotlib.pyplot as plt  # noqa: E402

plt.rcParams.update({"figure.dpi": 100, "savefig.dpi": 120, "axes.grid": True,
                     "grid.alpha": 0.3, "svg.fonttype": "path"})  # SVG needs no fonts


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def by_key(rows, key):
    out = {}
    for r in rows:
        out.setdefault(r[key], []).append(r)
    return out


def save(fig, stem, formats):
    for ext in formats:
        fig.savefig(f"{stem}.{ext}", bbox_inches="tight")
    plt.close(fig)


def run_title(run_dir):
    """The run's scenario and window from its report.json, else the folder's name."""
    try:
        with open(os.path.join(run_dir, "report.json")) as f:
            report = json.load(f)
        # "scenarios/x.yaml (embedded: ...)" names the embedded default: keep the file's name.
        scenario = str(report.get("scenario", "")).split(" (")[0]
        name = os.path.basename(scenario) or os.path.basename(os.path.abspath(run_dir))
        window = report.get("window")
        if isinstance(window, dict) and window.get("name"):
            name += f", {window['name']} window"
        return name
    except (OSError, ValueError):
        return os.path.basename(os.path.abspath(run_dir))


def plot_wheels(run_dir):
    """Vertical wheel/rail force and rail deflection under each wheel against time (the wheels
    are metres apart, so against position their lines would not overlap)."""
    rows = read_rows(os.path.join(run_dir, "wheels.csv"))
    if not rows:
        raise SystemExit(f"{run_dir}/wheels.csv: no rows")
    fig, (ax_q, ax_z) = plt.subplots(2, 1, sharex=True, figsize=(9, 6))
    for wheel, rs in by_key(rows, "wheel").items():
        s = [float(r["time_s"]) * 1e3 for r in rs]
        ax_q.plot(s, [float(r["Q_N"]) / 1e3 for r in rs], lw=0.8, label=wheel)
        ax_z.plot(s, [float(r["rail_dz_m"]) * 1e3 for r in rs], lw=0.8, label=wheel)
    # Short labels: the two axes share the left margin, a long one runs into the other's.
    ax_q.set_ylabel("wheel/rail force Q (kN)")
    ax_z.set_ylabel("rail deflection (mm, down)")
    ax_z.set_xlabel("time (ms)")
    fig.align_ylabels((ax_q, ax_z))
    ax_q.legend(ncol=4, fontsize="small")
    ax_q.set_title(f"{run_title(run_dir)}: vertical force and rail deflection under each wheel")
    save(fig, os.path.join(run_dir, "fig_wheels"), ["png"])


STYLE = {"standard": dict(color="black", lw=1.6), "implicit-inprocess": dict(color="tab:red", lw=1.2, ls="--")}
# Newmark with the explicit track's lumped mass (compare --lumped): a reference of its own.
LUMPED_STYLE = dict(color="tab:green", lw=1.2, ls="-.")


def plot_series(study_dir, spec):
    """One quantity of the chosen wheel against its position, every run overlaid."""
    series = by_key(read_rows(os.path.join(study_dir, spec["series"])), "run")
    fig, ax = plt.subplots(figsize=(9, 4.5))
    column, scale = spec["column"], spec["scale"]
    for run in spec["runs"]:
        rs = series.get(run["name"], [])
        if not rs:
            continue
        style = LUMPED_STYLE if run["role"] == "implicit-inprocess" and run.get("mass") == "lumped" \
            else STYLE.get(run["role"], dict(lw=0.9))
        ax.plot([float(r["position_m"]) for r in rs], [float(r[column]) * scale for r in rs],
                label=run["label"], **style)
    ax.set_xlabel("wheel position along the route (m)")
    ax.set_ylabel(spec["ylabel"])
    ax.set_title(spec["title"])
    ax.legend(fontsize="small")
    save(fig, os.path.join(study_dir, spec["file"]), spec["formats"])


def plot_speedup_error(study_dir, spec, table):
    explicit = [r for r in table["rows"] if r["track_solver"] == "explicit"]
    # Subcycled runs (unscaled, multi-rate) are not on the m_c axis: drawn as stars at 0.
    subcycled = [r for r in explicit if r.get("subcycling")]
    rows = [r for r in explicit if not r.get("subcycling")]
    rows.sort(key=lambda r: r["max_added_mass_kg"])
    mc = [r["max_added_mass_kg"] for r in rows]
    fig, (ax_s, ax_e) = plt.subplots(1, 2, figsize=(10, 4))
    ax_s.plot(mc, [r["speedup_vs_standard"] for r in rows], "o-", label="CPU_standard / CPU")
    if rows and rows[0]["speedup_vs_implicit_inprocess"] is not None:
        ax_s.plot(mc, [r["speedup_vs_implicit_inprocess"] for r in rows], "s--",
                  label="CPU_implicit-inprocess / CPU")
    paper = spec.get("paper")
    if paper:
        ax_s.plot(paper["max_added_mass_kg"], paper["speedup"], "D", color="grey",
                  label="paper, Table 3 (CPU_ref / CPU)")
        ax_e.plot(paper["max_added_mass_kg"], paper["max_rel_displacement_diff_pct"], "D",
                  color="grey", label="paper, Table 3 (max rel. displacement)")
    for r in subcycled:
        # The rotary-inertia row is subcycled too: its own marker and name, so the two stars
        # at m_c = 0 can be told apart.
        rotary = bool(r.get("rotary_inertia_scaling"))
        name = "subcycled, rotary inertia scaled" if rotary else "unscaled, subcycled"
        marker, color = ("P", "tab:purple") if rotary else ("*", "tab:green")
        ax_s.plot([0], [r["speedup_vs_standard"]], marker, markersize=12, color=color,
                  label=f"{name} (CPU_standard / CPU)")
        ax_e.plot([0], [r["max_rel_displacement_diff_pct"]], marker, markersize=12,
                  color=color, label=f"{name} (rail displacement)")
    ax_s.set_xlabel("m_c, largest added mass per node (kg)")
    ax_s.set_ylabel("speed-up (CPU time ratio)")
    ax_s.legend(fontsize="small")
    ax_e.plot(mc, [r["max_rel_displacement_diff_pct"] for r in rows], "o-",
              label="max rel. rail displacement difference")
    ax_e.plot(mc, [r["max_rel_force_diff_pct"] for r in rows], "s--",
              label="max rel. peak wheel/rail force difference")
    ax_e.set_xlabel("m_c, largest added mass per node (kg)")
    ax_e.set_ylabel("difference to the standard run (%)")
    ax_e.legend(fontsize="small")
    fig.suptitle(spec["title"])
    save(fig, os.path.join(study_dir, spec["file"]), spec["formats"])


def plot_study(study_dir):
    with open(os.path.join(study_dir, "figures.json")) as f:
        figures = json.load(f)
    with open(os.path.join(study_dir, figures["table"])) as f:
        table = json.load(f)
    for spec in figures["figures"]:
        if spec["kind"] == "series":
            plot_series(study_dir, spec)
        elif spec["kind"] == "speedup_error":
            plot_speedup_error(study_dir, spec, table)
        else:
            raise SystemExit(f"figures.json: unknown figure kind {spec['kind']!r}")


def main(argv):
    if len(argv) != 3 or argv[1] not in ("wheels", "study"):
        raise SystemExit(__doc__)
    (plot_wheels if argv[1] == "wheels" else plot_study)(argv[2])


if __name__ == "__main__":
    main(sys.argv)
