"""The report's M37 laboratory model dropped from 6 to 30 in: the peak deceleration of each mass
against the drop height, from Python.

    PYTHONPATH=build/python python3 examples/python/drop_height_study.py [--out peak_g.png]

Prints the table; with matplotlib (Debian's python3-matplotlib) it also draws peak_g.png. The
curve is explained in README.md next to this script.
"""

import argparse
import concurrent.futures
import os

import dropgrid

HERE = os.path.dirname(os.path.abspath(__file__))
M37 = os.path.join(HERE, "..", "m37", "m37.yaml")
MASSES = {1: "M1 motor", 2: "M2 load", 5: "M5 cantilever", 6: "M6 cantilever", 13: "M3 wheel", 14: "M4 wheel"}


def peaks_at(height):
    model = dropgrid.read_model(M37)
    model.set("drop.height", height)
    result = dropgrid.run(model)
    assert result.complete, result.summary.get("failure")
    peaks = {node: result.peak_g(node) for node in MASSES}
    crush = max(p["max_crush"] for p in result.summary["cushions"])
    return peaks, crush


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="peak_g.png", help="picture to write (needs matplotlib)")
    args = parser.parse_args()

    heights = [6.0, 9.0, 12.0, 15.0, 18.0, 21.0, 24.0, 27.0, 30.0]
    with concurrent.futures.ThreadPoolExecutor() as pool:  # runs release the GIL: the drops run side by side
        runs = list(pool.map(peaks_at, heights))
    peaks = [r[0] for r in runs]
    crushes = [r[1] for r in runs]

    print("peak deceleration (g) of each mass, and the largest pad crush (in)")
    print("height (in) " + "".join(f"{name:>15}" for name in MASSES.values()) + f"{'max crush':>12}")
    for h, p, c in zip(heights, peaks, crushes):
        print(f"{h:11.0f} " + "".join(f"{p[n]:15.2f}" for n in MASSES) + f"{c:12.3f}")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed (python3-matplotlib): no picture")
        return
    fig, (ax, bx) = plt.subplots(1, 2, figsize=(11, 4.6), dpi=110, gridspec_kw={"width_ratios": [3, 2]})
    styles = ["-o", "-s", "--^", "--v", ":D", ":x"]
    for (node, name), style in zip(MASSES.items(), styles):
        ax.plot(heights, [p[node] for p in peaks], style, label=name)
    ax.set_xlabel("drop height (in)")
    ax.set_ylabel("peak deceleration (g)")
    ax.set_ylim(0, None)
    ax.set_title("peak g: set by the crush forces, not the height")
    ax.grid(True, alpha=0.3)
    ax.legend(ncol=2, fontsize=9, loc="lower right")
    bx.plot(heights, crushes, "-o", color="black")
    bx.set_xlabel("drop height (in)")
    bx.set_ylabel("largest pad crush (in)")
    bx.set_ylim(0, None)
    bx.set_title("the height goes into the stroke")
    bx.grid(True, alpha=0.3)
    fig.suptitle("M37 laboratory model (TR 70-55-AD) on constant-force pads, dropped from 6 to 30 in")
    fig.tight_layout()
    fig.savefig(args.out)
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
