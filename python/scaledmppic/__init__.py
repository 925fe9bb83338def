# -----------------------------------------------------------------------------
# scaledmppic: the Python side of scaledMPPICFoam - reading what OpenFOAM and
# our function objects write, statistics of bed profiles, the n_p sweep and
# its report, and small test and benchmark cases.
#
#   foamio        ASCII fields, time folders, postProcessing/ tables and the
#                 divergence guard's verdict
#   bedstats      axial eps_s profiles and their noise
#   deviation     the deviation of profiles (paper Eq. 44) and noise floors
#   sweep         one run of the sweep: make, run, stop, continue, measure
#   sweepreport   CSV tables, charts and report.md of a sweep
#   bubbles       bubbles found and tracked in eps_s snapshots (bubblingCheck)
#   profiling     attribution of perf samples to the solver's phases
#   case          small bed cases from the tutorials, running and comparing
#   benchmarkcases  the cases of validation/benchmark and profileBreakdown
#
# The command-line tools (bin/, validation/) and the tests put the folder
# above this one on sys.path (one line each) and import the package.
# Needs numpy (and matplotlib for charts): Debian's python3.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os

#: The repository's root folder (tutorials/, validation/, ...)
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))))
