#!/usr/bin/python3
"""Plot of a `gspm sweep`: error against total seconds, log-log.

    /usr/bin/python3 verify/plot_sweep.py DIR/sweep.json DIR/error-vs-time

writes DIR/error-vs-time.png and .svg: one curve per gather method x sample
count (x spp when the photon runs have several; the photon count labelled on
its points), the path tracer as its own curve, and the Pareto front over
every point. gspm sweep runs it after the runs; it can be run again by hand
on a sweep.json. Exit code 3: no matplotlib (plot_output.py).
"""
import sys

from plot_output import pyplot, save, sweep_and_stem

plt = pyplot("plot_sweep")


def short_count(n):
    for div, suffix in ((1e6, "M"), (1e3, "k")):
        if n >= div:
            v = n / div
            return ("%g" % v) + suffix
    return str(n)


def points_of(sweep):
    """(curve, photons, seconds, error, id) per setting: the seed means when
    the sweep ran several seeds, else each run."""
    metric = sweep["metric"]
    out = []
    if sweep.get("aggregates"):
        for a in sweep["aggregates"]:
            s = a["setting"]
            out.append((s["curve"], s.get("photons"), s["spp"], a["mean_total_s"],
                        a["mean_" + metric], a["id"]))
    else:
        for r in sweep["runs"]:
            if not r["ok"]:
                continue
            s = r["setting"]
            m = r["metrics"]
            value = m["masked"][metric[7:]] if metric.startswith("masked_") else m[metric]
            out.append((s["curve"], s.get("photons"), s["spp"], r["seconds"]["total"], value,
                        r["id"]))
    return [p for p in out if p[3] > 0 and p[4] > 0]


def main():
    sweep, stem = sweep_and_stem("plot_sweep")
    metric = sweep["metric"]
    points = points_of(sweep)
    fig, ax = plt.subplots(figsize=(9, 6.5), dpi=100)
    def sample_count(curve):
        digits = "".join(ch for ch in curve.split()[-1] if ch.isdigit())
        return int(digits) if digits else 0

    # One colour per sample set, one line style per gather: projection and
    # rays of the same samples sit side by side in the same colour.
    photon_curves = sorted({p[0] for p in points if p[0] != "path tracer"},
                           key=lambda c: (sample_count(c), c))
    sample_sets = sorted({c.split()[-1] for c in photon_curves}, key=lambda c: sample_count(c))
    colours = {s: plt.cm.viridis(i / max(1, len(sample_sets) - 1) * 0.85)
               for i, s in enumerate(sample_sets)}
    markers = {"projection": "o", "rays": "s"}
    # Several spp: one curve per spp too (a curve through 1, 4 and 16 spp
    # would zigzag), the marker then telling the spp apart.
    photon_spp = sorted({p[2] for p in points if p[0] != "path tracer"})
    spp_markers = dict(zip(photon_spp, "v^osDph*"))
    curves = [(c, None) for c in photon_curves]
    if len(photon_spp) > 1:
        curves = [(c, k) for c in photon_curves for k in photon_spp]
    for curve, spp in curves + [("path tracer", None)]:
        pts = sorted((p for p in points if p[0] == curve and spp in (None, p[2])),
                     key=lambda p: (p[1] or 0, p[2]))
        if not pts:
            continue
        xs = [p[3] for p in pts]
        ys = [p[4] for p in pts]
        if curve == "path tracer":
            ax.plot(xs, ys, "k--^", lw=1.5, ms=6, label="path tracer (labels: spp)")
            for p in pts:
                ax.annotate("%d spp" % p[2], (p[3], p[4]), textcoords="offset points",
                            xytext=(4, -11), fontsize=7, color="k")
            continue
        gather, samples = curve.split()[0], curve.split()[-1]
        marker = markers.get(gather, "d") if spp is None else spp_markers[spp]
        label = curve if spp is None else "%s, %d spp" % (curve, spp)
        ax.plot(xs, ys, "-" if gather == "projection" else ":", marker=marker, ms=5, lw=1.2,
                color=colours[samples], label=label)
        for p in pts:
            ax.annotate(short_count(p[1]), (p[3], p[4]), textcoords="offset points",
                        xytext=(3, 3), fontsize=6, color=colours[samples])
    # The y range of the photon runs and the path tracer near them: a 1-spp
    # probe far above would squeeze every photon curve into one line.
    photon_errors = [p[4] for p in points if p[0] != "path tracer"]
    if photon_errors:
        top = max(photon_errors) * 1.6
        clipped = [p for p in points if p[4] > top]
        ax.set_ylim(min(p[4] for p in points) / 1.3, top)
        if clipped:
            ax.text(0.01, 0.99, "off the top: " + ", ".join(
                "%s %d spp (%.3g s, %.3g)" % (p[0], p[2], p[3], p[4]) for p in clipped),
                transform=ax.transAxes, va="top", fontsize=7)
    front = sorted(((f["seconds"], f[metric]) for f in sweep.get("pareto_front", [])
                    if f["seconds"] > 0 and f[metric] > 0))
    if front:
        ax.step([f[0] for f in front], [f[1] for f in front], where="post", color="red",
                lw=2.5, alpha=0.35, label="Pareto front (all runs)", zorder=0)
    rec = sweep.get("recommendation")
    if rec and rec.get("found"):
        ax.plot([rec["seconds"]], [rec[metric]], "*", color="red", ms=16, zorder=5,
                label="recommended (%s)" % rec["asked"])
    ax.set_xscale("log")
    ax.set_yscale("log")
    w, h = sweep["resolution"]
    ax.set_xlabel("total time per run [s] (photon trace + kd-tree + precompute + render, "
                  "%d thread%s)" % (sweep["threads"], "" if sweep["threads"] == 1 else "s"))
    unit = "relative" if "rel_mse" in metric else "linear radiance"
    ax.set_ylabel("%s against the reference [%s]" % (metric, unit))
    ax.set_title("%s, %dx%d: error against time (labels: photons)" % (sweep["scene"], w, h))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, loc="best", ncol=2)
    fig.tight_layout()
    save(fig, stem)
    return 0


if __name__ == "__main__":
    sys.exit(main())
