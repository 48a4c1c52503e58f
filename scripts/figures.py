#!/usr/bin/env python3
"""Draws the multibody model's figures in sim-core/README.md from the CSV files
`cargo run --release -p omnimod-sim --example effects -- DIR` writes:

    python3 scripts/figures.py DIR docs

- multibody_load_shift.png: a pair told 120 mm/s from rest, its axles' loads;
- multibody_chain_heading.png: the heading error against the kinematic model of
  chains of 1 to 4 modules on routine 1's twists, and its RMSE by length;
- multibody_roller_spectrum.png: a lone module driving straight, the spectrum of its
  chassis's vertical acceleration, the roller-passing frequency and its harmonics.

Needs matplotlib (pip install matplotlib).
"""

import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def smooth(values, width):
    """A centred moving average over `width` samples."""
    half = width // 2
    out = []
    for i in range(len(values)):
        window = values[max(0, i - half) : i + half + 1]
        out.append(sum(window) / len(window))
    return out


def load_shift(data, out):
    d = read(data / "load_shift.csv")
    m = {k: v[0] for k, v in read(data / "load_meta.csv").items()}
    t = [1000 * x for x in d["t_s"]]
    step = d["t_s"][1] - d["t_s"][0]
    width = max(1, round(0.02 / step))
    rest = [i for i, x in enumerate(d["t_s"]) if -0.2 < x <= 0]
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7.5, 6))
    top.plot(t, d["vx_mm_s"], color="black")
    top.set_ylabel("forward speed (mm/s)")
    top.set_title(
        f"A pair told 120 mm/s at t = 0: {m['accel_mm_s2'] / 1000:.2f} m/s^2 over the first "
        f"{1000 * m['window_to_s']:.0f} ms"
    )
    top.grid(alpha=0.3)
    for key, colour, sign, name in [
        ("front_n", "tab:blue", -1, "front"),
        ("rear_n", "tab:red", 1, "rear"),
    ]:
        base = sum(d[key][i] for i in rest) / len(rest)
        bottom.plot(t, d[key], color=colour, lw=0.4, alpha=0.35)
        bottom.plot(t, smooth(d[key], width), color=colour, lw=1.6,
                    label=f"{name} module's wheels (20 ms mean)")
        w0, w1 = 1000 * m["window_from_s"], 1000 * m["window_to_s"]
        bottom.hlines(base + sign * m["statics_n"], w0, w1, colors=colour, linestyles=":",
                      lw=1.5)
        bottom.hlines(base + sign * m["with_hub_inertia_n"], w0, w1, colors=colour,
                      linestyles="--", lw=1.5)
    bottom.plot([], [], color="gray", ls=":", label="rest +- m a h / p")
    bottom.plot([], [], color="gray", ls="--", label="rest +- (m a h + 4 I_hub a / r) / p")
    bottom.set_xlabel("time since the command (ms)")
    bottom.set_ylabel("normal load (N)")
    bottom.set_xlim(-200, 600)
    bottom.set_ylim(0, 12)
    bottom.grid(alpha=0.3)
    bottom.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    fig.savefig(out / "multibody_load_shift.png", dpi=110)
    plt.close(fig)


def chain_heading(data, out):
    d = read(data / "chain_heading.csv")
    r = read(data / "chain_rmse.csv")
    fig, (left, right) = plt.subplots(
        1, 2, figsize=(9, 4), gridspec_kw={"width_ratios": [2.2, 1]}
    )
    for n in range(1, 5):
        left.plot(d["t_s"], d[f"n{n}"], label=f"{n} module{'s' if n > 1 else ''}")
    left.set_xlabel("time (s)")
    left.set_ylabel("heading, multibody - kinematic (rad)")
    left.set_title("Routine 1's twists, 5 s segments")
    left.grid(alpha=0.3)
    left.legend()
    right.bar([int(n) for n in r["n"]], r["theta_rmse_rad"], color="tab:gray")
    right.set_xlabel("modules in the chain")
    right.set_ylabel("theta RMSE (rad)")
    right.set_xticks([1, 2, 3, 4])
    right.grid(alpha=0.3, axis="y")
    fig.tight_layout()
    fig.savefig(out / "multibody_chain_heading.png", dpi=110)
    plt.close(fig)


def roller_spectrum(data, out):
    d = read(data / "roller_spectrum.csv")
    meta = read(data / "roller_meta.csv")
    f0 = meta["roller_hz"][0]
    fig, (ax, low) = plt.subplots(
        2, 1, sharex=True, figsize=(7.5, 5.5), gridspec_kw={"height_ratios": [2, 1]}
    )
    for a in (ax, low):
        k = 1
        while k * f0 <= d["f_hz"][-1]:
            a.axvline(k * f0, color="tab:red", lw=0.8, ls="--", alpha=0.6)
            k += 1
        a.grid(alpha=0.3)
    top = max(d["accel_mm_s2"])
    ax.plot(d["f_hz"], d["accel_mm_s2"], color="black", lw=1)
    ax.text(
        f0,
        0.95 * top,
        f"  rollers pass at {f0:.2f} Hz\n  ({int(meta['rollers'][0])} rollers x "
        f"{meta['wheel_speed_rad_s'][0]:.2f} rad/s / 2 pi);\n  dashed: its multiples",
        color="tab:red",
        va="top",
    )
    ax.set_ylabel("vertical acceleration (mm/s^2)")
    ax.set_title("A lone module driving straight: the rollers' impacts shake the chassis")
    low.plot(d["f_hz"], [1000 * h for h in d["heave_mm"]], color="tab:blue", lw=1)
    low.set_ylabel("heave (um)")
    low.set_xlabel("frequency (Hz)")
    low.set_xlim(0, d["f_hz"][-1])
    fig.tight_layout()
    fig.savefig(out / "multibody_roller_spectrum.png", dpi=110)
    plt.close(fig)


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: figures.py DATA_DIR OUT_DIR")
    data, out = Path(sys.argv[1]), Path(sys.argv[2])
    out.mkdir(parents=True, exist_ok=True)
    load_shift(data, out)
    chain_heading(data, out)
    roller_spectrum(data, out)


if __name__ == "__main__":
    main()
