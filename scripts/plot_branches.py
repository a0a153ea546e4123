#!/usr/bin/env python3
"""Redraw the branch figures of a runner job folder from its CSV tables.

The documented example of plotting the tables elsewhere (the runner draws its
own figures; this script is a convenience). It reads equilibria.csv, cycles.csv,
special_points.csv, regions.csv and manifest.json (columns in results/README.md)
and writes py_fig4_radii.png, py_fig5_biases.png and (kind "branches")
py_fig6_frequency.png:

    pip install -r scripts/requirements.txt
    python3 scripts/plot_branches.py results/xc_sweep [--out DIR]

Folders of kind "branches" (the xc study, the yc family) and "forced_branch"
(a forced response curve in eps or Omega) are drawn; any other kind (stability
maps, forced time series and maps, which the runner draws itself) is refused
with a message saying so. Stable pieces solid, unstable dashed; Hopf points (H),
folds (LP), period doublings (PD), tori (NS) and branch points (BP) marked and
labelled on the branch; the tasks of a sweep overlaid, one colour each; with a
single task the regions shaded and named.
"""

import argparse
import csv
import json
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MARKS = {"hopf": "H", "fold": "LP", "period_doubling": "PD", "torus": "NS", "branch_point": "BP"}


def read(folder, name):
    """The rows of folder/name.csv as dicts (none if the job did not write it)."""
    path = folder / f"{name}.csv"
    if not path.exists():
        return []
    with path.open(newline="") as f:
        return list(csv.DictReader(f))


def num(row, key):
    try:
        return float(row[key])
    except (KeyError, ValueError):
        return float("nan")


def by_task(rows):
    groups = defaultdict(list)
    for r in rows:
        groups[int(r["task"])].append(r)
    return groups


def pieces(rows, key, stable_of):
    """Consecutive rows with the same key, each with its majority stability;
    a piece starts at the previous piece's last row so that the pieces meet."""
    out = []
    for r in rows:
        if out and out[-1][0] == key(r):
            out[-1][1].append(r)
        else:
            out.append((key(r), ([out[-1][1][-1]] if out else []) + [r]))
    return [(2 * sum(map(stable_of, p)) > len(p), p) for _, p in out]


def on_branch(cycles, special, index, cycle_value):
    """Where the index-th special point of its branch sits on the branch: a
    branch's segment goes up by one after each of its special points, so the
    point is the first row of the next segment (the nearest parameter if not)."""
    rows = [r for r in cycles if r["branch"] == special["branch"]]
    after = [r for r in rows if int(r["segment"]) == index + 1]
    if not after:
        if not rows:
            return None
        after = [min(rows, key=lambda r: abs(num(r, "parameter") - num(special, "parameter")))]
    return cycle_value(after[0])


def draw(ax, job, cycle_value, fixed_value, hopf_value):
    """One panel: every task's cycles (thick), fixed point (thin), marks."""
    tasks = sorted(set(job["cycles"]) | set(job["equilibria"]))
    single = len(tasks) == 1
    stable = lambda r: r["stable"] == "true"  # noqa: E731
    for i, task in enumerate(tasks):
        color = "tab:blue" if single else plt.cm.viridis(0.8 * i / (len(tasks) - 1))
        fixed_color = "k" if single else color
        cycles = job["cycles"].get(task, [])
        segment = lambda r: (r["branch"], r["segment"])  # noqa: E731
        for k, (ok, p) in enumerate(pieces(cycles, segment, stable)):
            # Consecutive segments of different branches are not joined.
            p = [r for r in p if r["branch"] == p[-1]["branch"]]
            label = job["labels"][task] if k == 0 and not single else None
            x = [num(r, "parameter") for r in p]
            ax.plot(x, [cycle_value(r) / job["ro"] for r in p], color=color, lw=2,
                    ls="-" if ok else "--", label=label)
        for ok, p in pieces(job["equilibria"].get(task, []), stable, stable):
            x = [num(r, "parameter") for r in p]
            ax.plot(x, [fixed_value(r) for r in p], color=fixed_color, lw=1,
                    ls="-" if ok else "--")
        seen = defaultdict(int)
        for s in job["special"].get(task, []):
            index = seen[s["branch"]]
            seen[s["branch"]] += 1
            if s["kind"] == "hopf":
                at = (num(s, "parameter"), hopf_value(s))
                ax.plot(*at, "o", mfc="w", mec="k")
                ax.annotate("H", at, xytext=(5, 6), textcoords="offset points")
            elif s["kind"] in MARKS:
                y = on_branch(cycles, s, index, cycle_value)
                if y is None:
                    continue
                at = (num(s, "parameter"), y / job["ro"])
                ax.plot(*at, "s", ms=5, mfc="w", mec=fixed_color)
                ax.annotate(MARKS[s["kind"]], at, xytext=(5, -12), textcoords="offset points")
    if single:
        for k, r in enumerate(job["regions"].get(tasks[0], [])):
            a, b = num(r, "start"), num(r, "end")
            if k % 2:
                ax.axvspan(a, b, color="0.92", zorder=0)
            ax.text(0.5 * (a + b), 1.01, r["name"], transform=ax.get_xaxis_transform(),
                    ha="center", va="bottom")
    else:
        ax.legend(loc="best")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", type=Path, help="a job's results folder")
    parser.add_argument("--out", type=Path, help="where to write (default: the folder)")
    args = parser.parse_args()
    out = args.out or args.folder
    out.mkdir(parents=True, exist_ok=True)

    manifest_path = args.folder / "manifest.json"
    if not manifest_path.exists():
        raise SystemExit(f"{args.folder}: no manifest.json (not a runner result folder)")
    manifest = json.loads(manifest_path.read_text())
    resolved = manifest["job"]
    kind = resolved.get("kind", "branches")
    if kind == "branches":
        parameter = resolved["continuation"]["parameter"]
    elif kind == "forced_branch":
        parameter = resolved["forced"]["branch"]["parameter"]
    else:
        raise SystemExit(
            f"{args.folder}: a {kind!r} job has no branches to draw; this script redraws "
            "kinds 'branches' and 'forced_branch' (the runner draws its own figures for "
            f"{kind!r} in the folder)")
    cycles, equilibria = read(args.folder, "cycles"), read(args.folder, "equilibria")
    if not cycles and not equilibria:
        raise SystemExit(f"{args.folder}: no cycles.csv or equilibria.csv")
    swept = list(resolved.get("sweep", {}))
    first = {int(r["task"]): r for r in reversed(cycles + equilibria)}
    job = {
        "cycles": by_task(cycles),
        "equilibria": by_task(equilibria),
        "special": by_task(read(args.folder, "special_points")),
        "regions": by_task(read(args.folder, "regions")),
        "labels": {t: ", ".join(f"{k} = {r[k]}" for k in swept) for t, r in first.items()},
        # Amplitudes over the depth of cut (a swept ro is not rescaled here).
        "ro": resolved["model"]["ro"],
    }
    for stem, title, symbol, keys in [
        ("py_fig4_radii", "Limit-cycle radii", "R", ("r1", "r2")),
        ("py_fig5_biases", "Limit-cycle biases", "B", ("b1", "b2")),
    ]:
        fig, axes = plt.subplots(2, 1, figsize=(12, 10), sharex=True)
        for ax, key, sub in zip(axes, keys, ("\u2081", "\u2082")):
            draw(ax, job, lambda r, k=key: num(r, k), lambda r: 0.0, lambda s: 0.0)
            ax.set_ylabel(f"{symbol}{sub} / r\u2080")
        axes[-1].set_xlabel(parameter)
        fig.suptitle(title)
        fig.savefig(out / f"{stem}.png", dpi=100)
        plt.close(fig)

    if kind != "branches":
        # A forced branch's frequency is the forcing's: nothing to draw.
        print(f"wrote py_fig4_radii.png, py_fig5_biases.png in {out}")
        return
    fig, ax = plt.subplots(figsize=(12, 7))
    job["ro"] = 1.0
    draw(ax, job, lambda r: num(r, "frequency"), lambda r: abs(num(r, "im1")),
         lambda s: num(s, "frequency"))
    ax.set_xlabel(parameter)
    ax.set_ylabel("\u03c9 / \u03c9\u2080")
    fig.suptitle("Limit-cycle frequency (thin: linear frequency at the fixed point)")
    fig.savefig(out / "py_fig6_frequency.png", dpi=100)
    plt.close(fig)
    print(f"wrote py_fig4_radii.png, py_fig5_biases.png, py_fig6_frequency.png in {out}")


if __name__ == "__main__":
    main()
