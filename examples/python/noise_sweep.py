#!/usr/bin/python3
"""Evaluates a model under noise from Python: mean steps per episode against the flip
probability p for each mode (default: the paper's crc and our belief), the episodes
played by vector_env worlds with load_policy (each world its own session, so a mode
with adaptive V is gs-eval's statistically, not episode for episode). Writes a CSV
and a plot (PNG with matplotlib, else SVG).

usage: examples/python/noise_sweep.py [--model finding_treat] [--modes crc,belief]
       [--p 0,0.1,0.2,0.3,0.4] [--episodes 200] [--out runs/python_sweep]
"""
import argparse
import math
import os

import guidescout


def write_svg(path, ps, table, title):
    """A log-scale line plot of mean steps against p, one line per mode."""
    w, h, left, bottom = 640, 400, 70, 50
    top = max(m + c for rows in table.values() for m, c in rows)
    lo, hi = 0.0, math.log10(max(top, 10.0))
    x = lambda i: left + (w - left - 20) * i / max(1, len(ps) - 1)
    y = lambda v: h - bottom - (h - bottom - 30) * (math.log10(max(v, 1.0)) - lo) / (hi - lo)
    colours = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"]
    parts = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{w}" height="{h}" font-family="sans-serif" font-size="12">',
             f'<text x="{w / 2}" y="18" text-anchor="middle">{title}</text>',
             f'<line x1="{left}" y1="{h - bottom}" x2="{w - 20}" y2="{h - bottom}" stroke="black"/>',
             f'<line x1="{left}" y1="30" x2="{left}" y2="{h - bottom}" stroke="black"/>',
             f'<text x="{w / 2}" y="{h - 12}" text-anchor="middle">bit-flip probability p</text>',
             f'<text x="16" y="{h / 2}" transform="rotate(-90 16 {h / 2})" text-anchor="middle">mean steps (log)</text>']
    for i, p in enumerate(ps):
        parts.append(f'<text x="{x(i)}" y="{h - bottom + 16}" text-anchor="middle">{p:g}</text>')
    for decade in range(0, int(hi) + 1):
        parts.append(f'<text x="{left - 6}" y="{y(10 ** decade) + 4}" text-anchor="end">{10 ** decade}</text>')
    for k, (mode, rows) in enumerate(table.items()):
        colour = colours[k % len(colours)]
        points = " ".join(f"{x(i)},{y(m)}" for i, (m, _) in enumerate(rows))
        parts.append(f'<polyline points="{points}" fill="none" stroke="{colour}" stroke-width="2"/>')
        parts.append(f'<text x="{w - 90}" y="{40 + 16 * k}" fill="{colour}">{mode}</text>')
    parts.append("</svg>")
    with open(path + ".tmp", "w") as f:
        f.write("\n".join(parts))
    os.replace(path + ".tmp", path)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--model", default="finding_treat")
    parser.add_argument("--modes", default="crc,belief")
    parser.add_argument("--p", default="0,0.1,0.2,0.3,0.4")
    parser.add_argument("--episodes", type=int, default=200)
    parser.add_argument("--envs", type=int, default=50)
    parser.add_argument("--out", default=os.path.join("runs", "python_sweep"))
    args = parser.parse_args()
    ps = [float(p) for p in args.p.split(",")]
    modes = args.modes.split(",")
    table = {}
    for mode in modes:
        table[mode] = []
        for p in ps:
            table[mode].append(guidescout.evaluate(args.model, mode=mode, p=p, episodes=args.episodes,
                                                   num_envs=args.envs))
            m, c = table[mode][-1]
            print(f"noise sweep: {mode:7} p = {p:<5g} {m:8.2f} ± {c:.2f}", flush=True)
    os.makedirs(args.out, exist_ok=True)
    csv = os.path.join(args.out, "sweep.csv")
    with open(csv + ".tmp", "w") as f:
        f.write("mode,p,mean_steps,ci95\n")
        for mode in modes:
            for p, (m, c) in zip(ps, table[mode]):
                f.write(f"{mode},{p},{m:.4f},{c:.4f}\n")
    os.replace(csv + ".tmp", csv)
    title = f"{args.model}: mean steps per episode against p"
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        for mode in modes:
            plt.errorbar(ps, [m for m, _ in table[mode]], yerr=[c for _, c in table[mode]], label=mode, capsize=3)
        plt.yscale("log"), plt.xlabel("bit-flip probability p"), plt.ylabel("mean steps"), plt.title(title)
        plt.legend()
        plot = os.path.join(args.out, "sweep.png")
        plt.savefig(plot + ".tmp.png", dpi=100)
        os.replace(plot + ".tmp.png", plot)
    except ImportError:
        plot = os.path.join(args.out, "sweep.svg")
        write_svg(plot, ps, table, title)
    print(f"noise sweep: wrote {csv} and {plot}")


if __name__ == "__main__":
    main()
