"""The slip boundary (the paper's Fig. 10) from Python: coresim.sweep over the friction coefficient,
plotted with matplotlib against the quasi-static limit and mu*m*g; writes a PNG.

    pip install ./python matplotlib
    python examples/python/slip_boundary.py [--mu 0.2,0.3,...] [--out out/python/slip_boundary.png]

Run from the repository root (the scenario path is relative to it)."""

import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

import coresim  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="assets/scenarios/rocky8_flat.ron")
    parser.add_argument("--mu", default="0.2,0.3,0.4,0.5,0.6,0.7,0.8")
    parser.add_argument("--out", default="out/python/slip_boundary.png")
    args = parser.parse_args()
    mus = [float(m) for m in args.mu.split(",")]
    points = coresim.sweep(args.scenario, mu=mus)
    for p in points:
        if "error" in p:
            print(f"mu = {p['mu']}: no point: {p['error']}")
    ok = [p for p in points if "error" not in p]
    slips = [p for p in ok if p["failure"] == "slip"]
    tips = [p for p in ok if p["failure"] == "tip"]
    print("   mu  fails at, N  how   quasi-static, N  mu*m*g, N")
    for p in ok:
        qs = p["quasi_static_n"]
        qs = f"{qs:15.2f}" if qs is not None else f"{'-':>15}"
        print(f"{p['mu']:5.2f}  {p['slip_force_n']:11.2f}  {p['failure']:4}  {qs}  {p['mu_weight_n']:9.2f}")

    fig, ax = plt.subplots(figsize=(6.4, 4.8), dpi=100)
    ax.plot([p["mu"] for p in slips], [p["slip_force_n"] for p in slips], "o-", label="simulated slip force")
    ax.plot([p["mu"] for p in slips], [p["quasi_static_n"] for p in slips], "s--", label="quasi-static limit")
    if tips:
        ax.plot([p["mu"] for p in tips], [p["slip_force_n"] for p in tips], "^", label="tips (a wheel lifts)")
    ax.plot([p["mu"] for p in ok], [p["mu_weight_n"] for p in ok], ":", label="mu*m*g")
    ax.set_xlabel("wheel-ground friction coefficient mu")
    ax.set_ylabel("horizontal force at the tool tip, N")
    ax.set_title("Slip boundary (rover slips above the line)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
