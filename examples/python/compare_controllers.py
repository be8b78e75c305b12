#!/usr/bin/python3
"""Compares DLS, paper LC³ and robust LC³ over a sweep of task gains, from Python.

For each gain K it writes a scenario (the UR10 from ur10_point's start to a point 0.3 m
away, every controller), runs them all as one batch with lc3sim.run (in parallel, the GIL
released), reads each run's metrics and trace as numpy arrays, and draws a figure:
peak commanded acceleration against the limit, settling time, and the commanded joint
velocities at the middle gain.

usage: PYTHONPATH=build/python /usr/bin/python3 examples/python/compare_controllers.py [-o DIR]
"""
import argparse
import os

import matplotlib

matplotlib.use("Agg")  # headless: no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import lc3sim  # noqa: E402

GAINS = [1.0, 2.0, 4.0, 8.0]
CONTROLLERS = {"dls": "DLS", "lc3_paper": "LC³ (paper)", "lc3_robust": "LC³ (robust)"}
STYLES = ["o-", "s-", "x--"]  # paper and robust LC³ coincide on the first two panels
SCENARIO = """name: gain_{index}
sim: {{duration: 8.0}}
robots: [{{name: ur10, model: ur10}}]
controllers:
  - {{name: dls, type: dls}}
  - {{name: lc3_paper, type: lc3, mode: paper}}
  - {{name: lc3_robust, type: lc3, mode: robust}}
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    task: {{gains: {gain}}}
    start: {{q: [0, -1.57, 1.57, -1.57, -1.57, 0], dq: [0, 0, 0, 0, 0, 0]}}
    targets: [{{position: [0.2, 0.2, -0.1], frame: start}}]
"""


def run_sweep(out):
    os.makedirs(out, exist_ok=True)
    files = []
    for index, gain in enumerate(GAINS):
        path = os.path.join(out, f"gain_{index}.yaml")
        with open(path, "w") as f:
            f.write(SCENARIO.format(index=index, gain=gain))
        files.append(path)
    result = lc3sim.run(files, os.path.join(out, "runs"))
    if result["failures"]:
        raise SystemExit(f"compare_controllers: runs failed: {result['failures']}")
    return os.path.join(out, "runs")


def collect(runs):
    """Per controller: peak commanded acceleration ratio and settling time for each gain."""
    peak = {c: [] for c in CONTROLLERS}
    settling = {c: [] for c in CONTROLLERS}
    for index in range(len(GAINS)):
        for controller in CONTROLLERS:
            chain = lc3sim.load_metrics(os.path.join(runs, f"gain_{index}-{controller}"))["chains"]["arm"]
            peak[controller].append(chain["peak_ratio"]["commanded"]["acceleration"])
            time = chain["settling_time_s"]
            settling[controller].append(np.nan if time is None else time)
    return peak, settling


def draw(runs, peak, settling, png):
    figure, axes = plt.subplots(1, 3, figsize=(15, 4.2))
    for (controller, label), style in zip(CONTROLLERS.items(), STYLES):
        axes[0].plot(GAINS, peak[controller], style, label=label)
        axes[1].plot(GAINS, settling[controller], style, label=label)
    axes[0].axhline(1.0, color="k", linestyle=":", linewidth=1)
    axes[0].set(xscale="log", yscale="log", xlabel="task gain K [1/s]",
                ylabel="peak |commanded acceleration| / limit",
                title="commanded acceleration against its limit")
    axes[1].set(xscale="log", xlabel="task gain K [1/s]", ylabel="settling time [s]",
                title="settling time (1 mm)")
    middle = GAINS.index(2.0)
    for controller, label in CONTROLLERS.items():
        trace = lc3sim.load_trace(os.path.join(runs, f"gain_{middle}-{controller}"))
        speed = np.abs(trace.joints("arm", "dq_cmd")).max(axis=1)
        axes[2].plot(trace.t, speed, label=label)
    axes[2].set(yscale="log", xlabel="t [s]", ylabel="largest |commanded joint velocity| [rad/s]",
                title=f"commanded joint speed, K = {GAINS[middle]}")
    for axis in axes[:2]:
        axis.set_xticks(GAINS, [f"{g:g}" for g in GAINS])
        axis.minorticks_off()
    for axis in axes:
        axis.grid(True, which="both", alpha=0.3)
        axis.legend()
    figure.suptitle("UR10, 0.3 m point-to-point: DLS against LC³ over the task gain")
    figure.tight_layout()
    figure.savefig(png, dpi=100)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("-o", "--output", default="results/python", help="output folder")
    args = parser.parse_args()
    runs = run_sweep(args.output)
    peak, settling = collect(runs)
    png = os.path.join(args.output, "compare_controllers.png")
    draw(runs, peak, settling, png)
    for controller, label in CONTROLLERS.items():
        ratios = ", ".join(f"{p:.3g}" for p in peak[controller])
        print(f"{label:14s} peak acceleration / limit at K = {GAINS}: {ratios}")
    print(f"compare_controllers: {len(GAINS) * len(CONTROLLERS)} runs, figure {png}")


if __name__ == "__main__":
    main()
