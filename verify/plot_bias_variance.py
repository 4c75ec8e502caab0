#!/usr/bin/python3
"""Bias^2 and variance of a `gspm sweep --seeds N` (N >= 2), against the
photon count and against the gather's sample count.

    /usr/bin/python3 verify/plot_bias_variance.py DIR/sweep.json OUT_STEM

writes OUT_STEM.png and .svg: on the left, per sample set (and spp), the
squared bias and the variance of one run against photons; on the right the
same against the sample count, per photon count. Squared bias is the
sweep's bias2 less variance / N: bias2 is the error of the mean of N runs,
which still holds that much noise. The path tracer's squared bias (it has
none of its own) is the reference's noise, the floor under every bias: a
grey line, from its run with the most spp. Run by hand after a sweep; exit code 3: no matplotlib.
"""
import sys

from plot_output import pyplot, save, sweep_and_stem

plt = pyplot("plot_bias_variance")


def split_of(a):
    """(squared bias, variance) of one run of an aggregate's setting."""
    bv = a["bias_variance"]
    return bv["bias2"] - bv["variance"] / bv["runs"], bv["variance"]


def sample_count(samples):
    digits = "".join(ch for ch in samples.split(":")[-1] if ch.isdigit())
    return int(digits) if digits else 0


def main():
    sweep, stem = sweep_and_stem("plot_bias_variance")
    rows = [a for a in sweep.get("aggregates", []) if "bias_variance" in a]
    if not rows:
        sys.stderr.write("plot_bias_variance: no bias_variance in %s (run the sweep with "
                         "--seeds 2 or more)\n" % sys.argv[1])
        return 2
    photon = [a for a in rows if a["setting"]["integrator"] == "photon"]
    path = [a for a in rows if a["setting"]["integrator"] == "path"]
    spps = sorted({a["setting"]["spp"] for a in photon})
    sample_sets = sorted({a["setting"]["samples"] for a in photon}, key=sample_count)
    photon_counts = sorted({a["setting"]["photons"] for a in photon})
    gathers = sorted({a["setting"]["gather"] for a in photon})
    colours = {s: plt.cm.viridis(i / max(1, len(sample_sets) - 1) * 0.85)
               for i, s in enumerate(sample_sets)}
    photon_colours = {n: plt.cm.plasma(i / max(1, len(photon_counts) - 1) * 0.85)
                      for i, n in enumerate(photon_counts)}
    spp_markers = dict(zip(spps, "v^osD"))

    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5.5), dpi=100, sharey=True)
    values = []

    def draw(ax, pts, x_of, colour, marker, label):
        pts = sorted(pts, key=x_of)
        xs = [x_of(a) for a in pts]
        bias2 = [split_of(a)[0] for a in pts]
        var = [split_of(a)[1] for a in pts]
        values.extend(var + [b for b in bias2 if b > 0])
        ax.plot(xs, var, "--", marker=marker, color=colour, ms=5, lw=1.2)
        # A squared bias below zero is noise around a bias too small to see.
        ax.plot([x for x, b in zip(xs, bias2) if b > 0], [b for b in bias2 if b > 0], "-",
                marker=marker, color=colour, ms=5, lw=1.8, label=label)

    for gather in gathers:
        for spp in spps:
            marker = spp_markers[spp]
            for s in sample_sets:
                pts = [a for a in photon if a["setting"]["samples"] == s and
                       a["setting"]["spp"] == spp and a["setting"]["gather"] == gather]
                if len(pts) > 1:
                    draw(left, pts, lambda a: a["setting"]["photons"], colours[s], marker,
                         "%s %s, %d spp" % (gather, s, spp))
            for n in photon_counts:
                pts = [a for a in photon if a["setting"]["photons"] == n and
                       a["setting"]["spp"] == spp and a["setting"]["gather"] == gather]
                if len(pts) > 1:
                    draw(right, pts, lambda a: sample_count(a["setting"]["samples"]),
                         photon_colours[n], marker, "%s %g photons, %d spp" % (gather, n, spp))
    # The path tracer with the most spp: the least noisy estimate of the floor.
    best_path = max(path, key=lambda a: a["setting"]["spp"]) if path else None
    floor = split_of(best_path)[0] if best_path else 0
    for ax in (left, right):
        if floor > 0:
            ax.axhline(floor, color="grey", ls=":", lw=2,
                       label="reference noise: the path tracer's bias$^2$ (%d spp)"
                       % best_path["setting"]["spp"])
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, loc="best")
    counts = sorted({sample_count(s) for s in sample_sets})
    right.set_xticks(counts)
    right.set_xticklabels([str(c) for c in counts])
    right.minorticks_off()
    if values:
        left.set_ylim(min(values + ([floor] if floor > 0 else [])) / 2, max(values) * 2)
    unit = "relative" if "rel_mse" in sweep["metric"] else "linear radiance$^2$"
    masked = ", without the pixels that see a light" if sweep["metric"].startswith(
        "masked_") else ""
    left.set_ylabel("bias$^2$, variance: per pixel and channel [%s]" % unit)
    left.set_xlabel("photons in the global map")
    right.set_xlabel("gather samples per point")
    w, h = sweep["resolution"]
    n = rows[0]["bias_variance"]["runs"]
    fig.suptitle("%s, %dx%d, %d seeds: squared bias (solid) and variance of one run (dashed)%s"
                 % (sweep["scene"], w, h, n, masked))
    fig.tight_layout()
    save(fig, stem)
    return 0


if __name__ == "__main__":
    sys.exit(main())
