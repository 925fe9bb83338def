# -----------------------------------------------------------------------------
# scaledmppic.bubbles: bubbles of a pseudo-2D bed found in eps_s snapshots
# and tracked from one snapshot to the next (validation/bubblingCheck).
#
# A snapshot is an array g[row, column] of eps_s on a structured grid, row 0
# at the bottom. The bed surface is the highest row whose width-averaged
# eps_s exceeds SURFACE_EPS; a bubble is a connected region (sharing faces)
# of cells with eps_s < VOID_EPS (a gas fraction above 0.75: the dual
# deposition the gas sees spreads each parcel over about two cells, so the
# core of a bubble four cells across holds 0.2-0.25; with 0.2 bed 1 quick
# showed a bubble in 27 of 41 snapshots, with 0.25 in 39, a bed of n_p 4000
# none with either), below the surface less SURFACE_MARGIN rows,
# that holds a whole BLOCK x BLOCK block of such cells inside the grid (so
# that a strip along a wall, or a gap of one or two cells, is not one). A
# bed with no row above SURFACE_EPS has no surface and no bubbles.
#
# Tracking: the bubbles of two snapshots `stride` intervals apart (a pair)
# are paired one to one, nearest centroids first, when their centroids are
# within MATCH_CELLS cells plus the larger bubble's equivalent radius of
# each other. A paired bubble rises when its centroid moved up by at least
# one cell (MIN_RISE); a void that stays where it is, its edge flickering,
# moves less. Only a bubble that rises over MIN_STEPS pairs in a row counts
# (voids that come and go at random places meet a void above them by
# chance, but not twice in a row). A bed bubbles when such a bubble rises
# in at least a quarter of the pairs. A cell per pair is the slowest rise
# counted, so the stride (pair_stride) makes it no faster than
# MIN_RISE_SPEED sqrt(g D) of the smallest bubble found (D of a BLOCK x
# BLOCK block): the bubbles of our pseudo-2D beds rise at 0.35-0.61
# sqrt(g D) of their median D (bed 1 quick 0.51-0.61, bed 2 quick
# 0.35-0.47), and with snapshots 0.02 s apart on 6.7 mm cells a cell per
# interval (0.33 m/s) is faster than bed 2's bubbles (0.20-0.27 m/s): a
# stride of 1 called 4 of 5 bubbling runs "not bubbling". Every snapshot
# starts a pair (k with k + stride), so no snapshot is left out. The
# figures: bubbles per snapshot, their equivalent diameters sqrt(4 A /
# pi), the rise velocities of the tracked pairs, and
# the lateral distribution of the rising bubbles (the share in the central
# half of the width against the two outer quarters), and the rising
# bubbles per second (each chain of rising steps counted once).
#
# The inlet pressure's spectrum is judged against red noise: an AR(1)
# process with the signal's lag-1 autocorrelation and variance
# (red_noise_test), since the windowed spectrum of any correlated noise has
# most of its power at low frequencies and a "peak" there.
# Needs numpy (Debian's python3). License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import math

import numpy as np

SURFACE_EPS = 0.2
VOID_EPS = 0.25
SURFACE_MARGIN = 2
BLOCK = 3
MATCH_CELLS = 3.0
MIN_RISE = 1.0
MIN_RISE_SPEED = 0.25
GRAVITY = 9.81
MIN_STEPS = 2
RISING_SHARE = 0.25


def surface_row(g):
    """The highest row whose width-averaged eps_s exceeds SURFACE_EPS, or
    -1 if there is none (no bed)."""
    rows = np.nonzero(g.mean(axis=1) > SURFACE_EPS)[0]
    return int(rows.max()) if len(rows) else -1


def _has_block(mask):
    """Whether a boolean array holds a whole BLOCK x BLOCK block of True."""
    ny, nx = mask.shape
    if ny < BLOCK or nx < BLOCK:
        return False
    m = mask.astype(int)
    # sums over every whole block, from the summed-area table
    s = np.zeros((ny + 1, nx + 1), int)
    s[1:, 1:] = m.cumsum(axis=0).cumsum(axis=1)
    blocks = s[BLOCK:, BLOCK:] - s[:-BLOCK, BLOCK:] - s[BLOCK:, :-BLOCK] \
        + s[:-BLOCK, :-BLOCK]
    return bool((blocks == BLOCK*BLOCK).any())


def find_bubbles(g):
    """The bubbles of one snapshot: a list of dicts with the centroid (row,
    col, in cells), the number of cells and the equivalent diameter (in
    cells)."""
    top = surface_row(g) - SURFACE_MARGIN
    if top <= 0:
        return []
    void = g < VOID_EPS
    void[top:, :] = False
    label = np.zeros(g.shape, int)
    out, n = [], 0
    ny, nx = g.shape
    for j0, i0 in zip(*np.nonzero(void)):
        if label[j0, i0]:
            continue
        n += 1
        label[j0, i0] = n
        stack, cells = [(j0, i0)], []
        while stack:
            a, b = stack.pop()
            cells.append((a, b))
            for c, d in ((a + 1, b), (a - 1, b), (a, b + 1), (a, b - 1)):
                if 0 <= c < ny and 0 <= d < nx and void[c, d] \
                        and not label[c, d]:
                    label[c, d] = n
                    stack.append((c, d))
        if not _has_block(label == n):
            continue
        cc = np.array(cells, float)
        out.append(dict(row=float(cc[:, 0].mean()), col=float(cc[:, 1].mean()),
                        cells=len(cells),
                        diameter=math.sqrt(4*len(cells)/math.pi)))
    return out


def pair(before, after):
    """One-to-one pairs (i, j) of the bubbles of two consecutive snapshots,
    nearest centroids first, within MATCH_CELLS plus the larger equivalent
    radius."""
    cands = []
    for i, b in enumerate(before):
        for j, a in enumerate(after):
            dist = math.hypot(a['row'] - b['row'], a['col'] - b['col'])
            if dist <= MATCH_CELLS + 0.5*max(a['diameter'], b['diameter']):
                cands.append((dist, i, j))
    used_i, used_j, out = set(), set(), []
    for _, i, j in sorted(cands):
        if i not in used_i and j not in used_j:
            used_i.add(i)
            used_j.add(j)
            out.append((i, j))
    return out


def smallest_diameter():
    """The equivalent diameter of the smallest bubble found, in cells: a
    BLOCK x BLOCK block."""
    return math.sqrt(4*BLOCK*BLOCK/math.pi)


def pair_stride(dt, cell):
    """The fewest snapshot intervals (dt, s) a pair must span so that a rise
    of MIN_RISE cells (of size cell, m) over it is no faster than
    MIN_RISE_SPEED sqrt(g D) of the smallest bubble found."""
    slowest = MIN_RISE_SPEED*math.sqrt(GRAVITY*smallest_diameter()*cell)
    return max(1, math.ceil(MIN_RISE*cell/(dt*slowest) - 1e-9))


def pairing_limit(dt, cell, stride):
    """The fastest rise (m/s) at which the smallest bubble found can still
    be paired: MATCH_CELLS plus its radius per pair. Snapshots too far
    apart lose bubbles that rise faster."""
    return (MATCH_CELLS + 0.5*smallest_diameter())*cell/(stride*dt)


def typical_rise(cell):
    """0.5 sqrt(g D) of the smallest bubble found (m/s), about what the
    beds' bubbles rise at (0.35-0.61 sqrt(g D), the header)."""
    return 0.5*math.sqrt(GRAVITY*smallest_diameter()*cell)


def track(snapshots, dt=1.0, cell=1.0, stride=1):
    """Bubbles over a sequence of snapshots (equally spaced by dt, cells of
    size cell), each paired with the one stride intervals later: a dict of
    figures (see the header) and the verdict."""
    found = [find_bubbles(g) for g in snapshots]
    nx = snapshots[0].shape[1] if snapshots else 1
    s = int(stride)
    # the rising steps over each pair (k, k + s): (k, i, j, rise)
    steps = []
    for k in range(len(found) - s):
        for i, j in pair(found[k], found[k + s]):
            rise = found[k + s][j]['row'] - found[k][i]['row']
            if rise >= MIN_RISE:
                steps.append((k, i, j, rise))
    # the rising steps that end at / start from each bubble, chained
    back, fwd = {}, {}
    for k, i, j, _ in steps:
        back[(k + s, j)] = back.get((k, i), 0) + 1
    for k, i, j, _ in reversed(steps):
        fwd[(k, i)] = fwd.get((k + s, j), 0) + 1
    pairs = max(len(found) - s, 0)
    counted, rises, cols = set(), [], []
    chains = 0
    for k, i, j, rise in steps:
        # a step of a bubble that rises over MIN_STEPS steps in a row
        if back.get((k, i), 0) + 1 + fwd.get((k + s, j), 0) >= MIN_STEPS:
            counted.add(k)
            chains += back.get((k, i), 0) == 0     # its first rising step
            rises.append(rise*cell/(s*dt))
            cols.append(0.5*(found[k][i]['col'] + found[k + s][j]['col']))
    diameters = [b['diameter']*cell for f in found for b in f]
    cols = np.array(cols)
    central = (cols + 0.5 >= 0.25*nx) & (cols + 0.5 <= 0.75*nx)
    res = dict(snapshots=len(snapshots),
               snapshots_with_bubbles=sum(1 for f in found if f),
               bubbles_per_snapshot=(float(np.mean([len(f) for f in found]))
                                     if found else 0.0),
               snapshot_pairs=pairs, pairs_with_rising_bubble=len(counted),
               rising_steps=len(rises),
               bubble_diameter_median=(float(np.median(diameters))
                                       if diameters else None),
               bubble_diameter_max=(float(max(diameters))
                                    if diameters else None),
               rise_velocity_median=(float(np.median(rises))
                                     if rises else None),
               rising_share_central_half=(float(central.mean())
                                          if len(cols) else None),
               # the bubbles seen rising (each chain of rising steps once;
               # each of the s interleaved sequences of pairs sees a bubble
               # once), and per second of the snapshots' span
               pair_stride=s,
               rising_bubbles=chains/s,
               rising_bubbles_per_s=(chains/(s*pairs*dt) if pairs else 0.0))
    res['bubbling'] = bool(pairs > 0 and len(counted) >= RISING_SHARE*pairs)
    return res


def band_share(x, dt, lo=1.0, hi=5.0, floor=0.3):
    """The share of the power above floor Hz that lies in [lo, hi] Hz, of a
    signal sampled every dt (mean removed, Hann window)."""
    x = np.asarray(x, float) - np.mean(x)
    spec = np.abs(np.fft.rfft(x*np.hanning(len(x))))**2
    f = np.fft.rfftfreq(len(x), dt)
    above = f > floor
    band = (f >= lo) & (f <= hi)
    return float(spec[band].sum()/max(spec[above].sum(), 1e-300))


def red_noise_test(x, dt, draws=400, seed=1):
    """The 1-5 Hz power share of x against AR(1) noise of the same lag-1
    autocorrelation and variance: (share, the noise's 95th percentile,
    the share of noise draws at or above x's)."""
    x = np.asarray(x, float) - np.mean(x)
    phi = float(np.clip(np.dot(x[:-1], x[1:])/max(np.dot(x, x), 1e-300),
                        -0.99, 0.99))
    rng = np.random.default_rng(seed)
    share = band_share(x, dt)
    null = []
    for _ in range(draws):
        e = rng.standard_normal(len(x))
        y = np.empty(len(x))
        y[0] = e[0]/math.sqrt(1 - phi*phi)
        for k in range(1, len(x)):
            y[k] = phi*y[k - 1] + e[k]
        null.append(band_share(y, dt))
    null = np.array(null)
    return share, float(np.percentile(null, 95)), float((null >= share).mean())
