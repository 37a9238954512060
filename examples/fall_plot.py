"""Falls a body and plots its head height: the paper's push, once per range table.

    python examples/fall_plot.py                      # a window (or head-height.png without one)
    python examples/fall_plot.py -o head-height.png   # a file

Needs the tentou package (pip install .) and matplotlib."""
import argparse
import os
import sys

import tentou

HERE = os.path.dirname(os.path.abspath(__file__))
MODELS = os.path.join(HERE, "..", "models")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("scenario", nargs="?", default=os.path.join(MODELS, "scenarios", "paper-push.yaml"))
    p.add_argument("--ranges", nargs="*", default=[None, os.path.join(MODELS, "ranges", "adult-30-50.yaml")],
                   help="range tables to compare (default: the scenario's, then adult 30-50)")
    p.add_argument("-o", "--output", help="write the plot here instead of showing it")
    args = p.parse_args(argv)

    import matplotlib
    if args.output or not os.environ.get("DISPLAY"):
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 4.5))
    for ranges in args.ranges:
        try:
            fall = tentou.fall(args.scenario, ranges=ranges)
        except tentou.Error as e:          # file:line:col: error: message
            print(f"fall_plot: {e}", file=sys.stderr)
            return 1
        name = os.path.splitext(os.path.basename(fall.report["ranges"] or "body's own"))[0]
        d, hic = fall.report["damage"], fall.report["head"]["hic15"]
        print(f"{name}: D = {d:.1f}, HIC15 = {hic:.1f}, {fall.end} at t = {fall.time[-1]:.3f} s")
        ax.plot(fall.time, fall.head_height, lw=2, label=f"{name} (D = {d:.0f})")
    ax.set_xlabel("time (s)")
    ax.set_ylabel("height of the head link origin (neck joint, m)")
    ax.set_title("Head height during the fall")
    ax.set_ylim(bottom=0)
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    if args.output or not os.environ.get("DISPLAY"):
        out = args.output or "head-height.png"
        fig.savefig(out, dpi=120)
        print(f"fall_plot: wrote {out}")
    else:
        plt.show()
    return 0


if __name__ == "__main__":
    sys.exit(main())
