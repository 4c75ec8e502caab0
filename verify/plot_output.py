"""What the plot scripts of verify/ share: their command line (SWEEP.json
OUT_STEM), matplotlib without a display (exit code 3 when it is missing:
Debian's python3-matplotlib; the pyenv python3 has none) and the atomic
writing of a figure as PNG and SVG."""
import json
import os
import sys


def sweep_and_stem(script):
    """The sweep.json named on the command line, read, and the output stem;
    exit 2 with the usage when they are not both there."""
    if len(sys.argv) != 3:
        sys.stderr.write("usage: %s.py SWEEP.json OUT_STEM\n" % script)
        sys.exit(2)
    with open(sys.argv[1]) as f:
        return json.load(f), sys.argv[2]


def pyplot(script):
    """matplotlib.pyplot on the Agg backend, or exit 3 naming `script`."""
    try:
        import matplotlib

        matplotlib.use("Agg")  # files only: no display on a server or in CI
        import matplotlib.pyplot as plt
    except ImportError:
        sys.stderr.write("%s: matplotlib is missing (apt-get install python3-matplotlib)\n"
                         % script)
        sys.exit(3)
    return plt


def save(fig, stem):
    """stem.png and stem.svg, each a temporary beside the file, then a rename,
    as every gspm output."""
    for ext in ("png", "svg"):
        tmp = "%s.tmp-%d.%s" % (stem, os.getpid(), ext)
        fig.savefig(tmp, format=ext)
        os.replace(tmp, stem + "." + ext)
