# -----------------------------------------------------------------------------
# scaledmppic.runmeasures: what the reference study measures in one run, from
# what OpenFOAM and our function objects wrote (validation/Allrun -bed
# reference; sweep.Run calls measure() for a run given lateral heights).
#
# - Time blocks: fieldAverage's mean M(t) from the window's start t0 is
#   written at every written time, so the mean over a block [ta, tb] is
#   (M(tb) (tb - t0) - M(ta) (ta - t0)) / (tb - ta). The blocks' scatter
#   gives a standard error of the whole window's mean, std(blocks)/sqrt(B),
#   that sees swings slower than half the window (the halves estimate of
#   bedstats has one degree of freedom).
# - The axial eps_s profile per block (1 - alpha.air, width averages).
# - Lateral eps_s and v_p (sum n_p V_p U_p / sum n_p V_p, from the means of
#   kinematicCloud:alphasU and :alphas) across the width at given heights.
#   Where the run wrote it, the flux is kinematicCloud:alphasUDisplacement,
#   the parcels' moves over the step (solidsFields): with the explicit
#   packing model the end-of-step velocity's width mean is not zero in a
#   closed bed (2.6-2.8 mm/s upward on bed 1 quick), the displacement
#   flux's is (doc/physics.md). result.json names the field (solids_flux).
# - The bed height (bedMonitor's, weighted by the step) and the inlet
#   pressure (inletPressure): its rms about its mean and its dominant
#   frequency (the peak of the mean periodogram of the blocks, Hann window).
# - The net solids flux per row, mean(alphasU_y) width-averaged: zero at
#   every height in a closed bed at steady state, so |flux| within its block
#   error says that the start-up has ended.
# - Packing: the largest time-averaged cell eps_s (gas side, 1 - alpha.air,
#   and the parcels' cell sums, kinematicCloud:alphas), the largest
#   instantaneous one of the written snapshots, and the share of cell-time
#   (bed cells: time-averaged eps_s above 0.1) above alphaPacked.
# Needs numpy (Debian's python3). License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os
import re

import numpy as np

from .bedstats import AxialProfiles
from .foamio import read_internal, time_dirs, read_dat

BLOCKS = 5              # time blocks of the window (2 s each over 10 s)
# the core-annulus test: the outer columns, this share of the width next
# to each wall; the core, the central half
WALL_SHARE, CORE_SHARE = 0.25, 0.5
BED_CELL_EPS = 0.1      # a cell of the bed: time-averaged eps_s above this
CLOUD = 'kinematicCloud'


def block_bounds(case, t0, t1, blocks=BLOCKS):
    """Written times (folder names) nearest the bounds of `blocks` equal
    parts of [t0, t1]; the first bound is t0 itself (None: no mean yet)."""
    tt = [t for t in time_dirs(case, t0, t1) if float(t) > t0 + 1e-9]
    if not tt or abs(float(tt[-1]) - t1) > 1e-9:
        raise ValueError('%s: no time %g written (the end of the window)'
                         % (case, t1))
    bounds = [None]
    for b in range(1, blocks + 1):
        want = t0 + b*(t1 - t0)/blocks
        bounds.append(min(tt, key=lambda t: abs(float(t) - want)))
    if len(set(bounds[1:])) < blocks:
        raise ValueError('%s: too few written times for %d blocks of '
                         '[%g, %g] s' % (case, blocks, t0, t1))
    return bounds


def block_means(case, field, bounds, t0, n=None):
    """The means of a field over the blocks between the bounds, from
    fieldAverage's <field>Mean (averaging from t0)."""
    out, prev, ta = [], 0.0, t0
    for t in bounds[1:]:
        tb = float(t)
        cur = np.array(read_internal(os.path.join(case, t, field + 'Mean'),
                                     n))*(tb - t0)
        out.append((cur - prev)/(tb - ta))
        prev, ta = cur, tb
    return out


def standard_error(blocks):
    """std(blocks)/sqrt(B) at each point: the standard error of the mean of
    B equal blocks taken as independent."""
    b = np.asarray(blocks, dtype=float)
    if len(b) < 2:
        raise ValueError('a standard error needs at least two blocks')
    return b.std(axis=0, ddof=1)/np.sqrt(len(b))


def table_window(case, name, column, t0, t1):
    """(times, steps, values) of a function object's table column in
    (t0, t1] (steps: the time each row stands for)."""
    tab = read_dat(case, name)
    t = np.array(tab.get('Time', []))
    if column not in tab or not len(t):
        raise ValueError('%s: no column %s in postProcessing/%s'
                         % (case, column, name))
    v = np.array(tab[column])
    dt = np.diff(np.concatenate([[t[0]], t]))
    sel = (t > t0 + 1e-12) & (t <= t1 + 1e-12)
    return t[sel], dt[sel], v[sel]


def weighted_blocks(t, w, v, t0, t1, blocks=BLOCKS):
    """Means of v weighted by w over equal blocks of [t0, t1]."""
    edges = np.linspace(t0, t1, blocks + 1)
    out = []
    for a, b in zip(edges[:-1], edges[1:]):
        s = (t > a) & (t <= b + 1e-12)
        out.append(float(np.sum(w[s]*v[s])/max(np.sum(w[s]), 1e-300)))
    return out


def peak_frequency(freqs, spectrum, low=0.25):
    """The frequency of a spectrum's highest peak above low, refined between
    the bins by a parabola through the log powers of the peak's bin and its
    neighbours (a block of 2 s has bins 0.5 Hz apart)."""
    s = np.where(freqs > low, spectrum, 0.0)
    k = int(np.argmax(s))
    if 0 < k < len(s) - 1 and min(s[k - 1], s[k + 1]) > 0:
        a, b, c = np.log(s[k - 1]), np.log(s[k]), np.log(s[k + 1])
        shift = 0.5*(a - c)/(a - 2*b + c) if a - 2*b + c < 0 else 0.0
        return float(freqs[k] + shift*(freqs[1] - freqs[0]))
    return float(freqs[k])


def pressure_statistics(t, p, t0, t1, blocks=BLOCKS, dt=1e-3):
    """The inlet pressure over [t0, t1]: (rms about the mean, dominant
    frequency in Hz, block rms values, block frequencies). Resampled onto a
    uniform dt (adaptive steps); each block's periodogram with a Hann
    window; the dominant frequency is the peak of the blocks' mean
    periodogram above 0.25 Hz (peak_frequency)."""
    grid = np.arange(t0, t1, dt)
    if len(t) < 8 or len(grid) < 8*blocks:
        raise ValueError('too few pressure samples for the statistics')
    q = np.interp(grid, t, p)
    parts = np.array_split(q - q.mean(), blocks)
    n = min(len(x) for x in parts)
    freqs = np.fft.rfftfreq(n, dt)
    spectra, block_f = [], []
    for x in parts:
        x = x[:n] - x[:n].mean()
        s = np.abs(np.fft.rfft(x*np.hanning(n)))**2
        spectra.append(s)
        block_f.append(peak_frequency(freqs, s))
    peak = peak_frequency(freqs, np.mean(spectra, axis=0))
    return (float(np.std(q)), peak,
            [float(np.std(x)) for x in parts], block_f)


def peak_power_share(t, p, t0, t1, halfwidth=0.75, low=0.25, high=20.0,
                     dt=1e-3):
    """(dominant frequency, share of the power within halfwidth Hz of it):
    the inlet pressure over [t0, t1] resampled onto dt, one Hann-windowed
    periodogram, powers between low and high Hz. A periodic regime (bands,
    slugs) puts most of its power into the peak; bubbling spreads it."""
    grid = np.arange(t0, t1, dt)
    if len(grid) < 64:
        raise ValueError('too few pressure samples for a spectrum')
    q = np.interp(grid, t, p)
    q = q - q.mean()
    freqs = np.fft.rfftfreq(len(q), dt)
    s = np.abs(np.fft.rfft(q*np.hanning(len(q))))**2
    band = (freqs >= low) & (freqs <= high)
    f0 = peak_frequency(freqs, np.where(band, s, 0.0), low)
    near = band & (np.abs(freqs - f0) <= halfwidth)
    return f0, float(s[near].sum()/max(s[band].sum(), 1e-300))


def gas_density(case):
    """rho of the gas (constant/transportProperties): the solver's p is
    kinematic, p/rho."""
    text = open(os.path.join(case, 'constant', 'transportProperties')).read()
    return float(re.search(r'rho\.\w+\s+([-+0-9.eE]+)\s*;', text).group(1))


def packing_limit(case):
    """alphaPacked of the particle stress model of the case's packing model
    (<packingModel>Coeffs of constant/cloudProperties; 0.6 if none)."""
    text = open(os.path.join(case, 'constant', 'cloudProperties')).read()
    model = re.search(r'\bpackingModel\s+(\w+)\s*;', text)
    start = text.find(model.group(1) + 'Coeffs') if model else -1
    m = re.search(r'alphaPacked\s+([0-9.eE+-]+)\s*;', text[max(start, 0):])
    return float(m.group(1)) if m else 0.6


# the solids flux fields of solidsFields, the preferred first: the parcels'
# displacements, then (runs made before it was written) their velocity
FLUX_FIELDS = ('alphasUDisplacement', 'alphasU')


def solids_flux_field(case, t):
    """The cloud's solids flux field whose time average the case wrote at
    the time folder t (its name without Mean): the displacement flux, or
    in a run made before that was written, the parcel-velocity flux."""
    for name in FLUX_FIELDS:
        field = CLOUD + ':' + name
        if os.path.exists(os.path.join(case, t, field + 'Mean')):
            return field
    raise ValueError('%s: no time average of %s at %s' % (
        case, ' or '.join(CLOUD + ':' + f for f in FLUX_FIELDS), t))


def measure(case, t0, t1, heights, blocks=BLOCKS):
    """The reference study's figures of one completed run (a dict of
    lists and floats for result.json)."""
    g = AxialProfiles(case)
    bounds = block_bounds(case, t0, t1, blocks)
    out = dict(blocks=blocks, block_times=[t0] + [float(b) for b in bounds[1:]])

    # axial eps_s per block
    gas = block_means(case, 'alpha.air', bounds, t0, g.n)
    axial = [g.rows_of(1 - a) for a in gas]
    out['axial_blocks'] = [a.tolist() for a in axial]
    out['axial_block_error'] = standard_error(axial).tolist()

    # lateral eps_s and v_p at each height, whole window and blocks
    alphas = block_means(case, CLOUD + ':alphas', bounds, t0, g.n)
    flux_field = solids_flux_field(case, bounds[-1])
    out['solids_flux'] = flux_field
    flux = block_means(case, flux_field, bounds, t0, g.n)
    lateral = []
    for h in heights:
        cells = g.row(h)
        eps_b = [1 - a[cells] for a in gas]
        vp_b = [f[cells, 1]/np.maximum(s[cells], 1e-12)
                for f, s in zip(flux, alphas)]
        s_all = np.mean([s[cells] for s in alphas], axis=0)
        f_all = np.mean([f[cells, 1] for f in flux], axis=0)
        lateral.append(dict(
            height=h, eps=np.mean(eps_b, axis=0).tolist(),
            eps_error=standard_error(eps_b).tolist(),
            vp=(f_all/np.maximum(s_all, 1e-12)).tolist(),
            vp_error=standard_error(vp_b).tolist()))
    out['x'] = g.x.tolist()
    out['lateral'] = lateral

    # the net solids flux per row: zero in a closed bed at steady state
    net = [g.rows_of(f[:, 1]) for f in flux]
    mean_net = np.mean(net, axis=0)
    net_error = standard_error(net)
    eps_mean = np.mean(axial, axis=0)
    bed_rows = eps_mean > BED_CELL_EPS
    out['net_flux'] = mean_net.tolist()
    out['net_flux_error'] = net_error.tolist()
    out['net_flux_rms'] = float(np.sqrt(np.mean(mean_net[bed_rows]**2)))
    out['net_flux_error_rms'] = float(np.sqrt(np.mean(net_error[bed_rows]**2)))
    # its scale: the rms of the rows' upward and downward solids flux
    up = [g.rows_of(np.abs(f[:, 1])) for f in flux]
    out['solids_flux_scale'] = float(np.sqrt(np.mean(
        np.mean(up, axis=0)[bed_rows]**2)))

    # bed height and inlet pressure
    t, w, hb = table_window(case, 'bedMonitor', 'bedHeight', t0, t1)
    hblocks = weighted_blocks(t, w, hb, t0, t1, blocks)
    out['bed_height'] = float(np.sum(w*hb)/np.sum(w))
    out['bed_height_blocks'] = hblocks
    out['bed_height_error'] = float(standard_error(hblocks))
    t, _, p = table_window(case, 'inletPressure', 'areaAverage(p)', t0, t1)
    rms, freq, rms_b, freq_b = pressure_statistics(t, p, t0, t1, blocks)
    out.update(pressure_rms=rms, pressure_frequency=freq,
               pressure_rms_blocks=rms_b, pressure_frequency_blocks=freq_b,
               pressure_rms_error=float(standard_error(rms_b)),
               pressure_frequency_error=float(standard_error(freq_b)))

    # packing
    packed = packing_limit(case)
    gas_mean = 1 - np.mean(gas, axis=0)
    out['alpha_packed'] = packed
    out['max_mean_eps_s'] = float(gas_mean.max())
    out['max_mean_cell_sum'] = float(np.mean(alphas, axis=0).max())
    bed = gas_mean > BED_CELL_EPS
    snaps = [s for s in time_dirs(case, t0, t1) if float(s) > t0 + 1e-9]
    above, count, peak = 0, 0, 0.0
    for s in snaps:
        e = 1 - np.array(read_internal(os.path.join(case, s, 'alpha.air'),
                                       g.n))
        above += int(np.sum(e[bed] > packed))
        count += int(np.sum(bed))
        peak = max(peak, float(e.max()))
    out['share_above_packed'] = above/max(count, 1)
    out['max_snapshot_eps_s'] = peak
    out['snapshots'] = len(snaps)
    return out


def width_fractions(n):
    """The fraction of the width at the centres of n equal columns in order
    across it, (i + 1/2)/n."""
    return (np.arange(n) + 0.5)/n


def column_mean(values, err, sel):
    """The mean of the selected columns' values and its error, the
    columns' errors combined in quadrature."""
    return (float(values[sel].mean()),
            float(np.sqrt(np.sum(err[sel]**2))/sel.sum()))


def core_annulus(vp, err):
    """Upward v_p in the core and downward in the outer columns, each
    beyond twice its block error: (verdict, core mean and error, wall mean
    and error), means over the columns, errors combined in quadrature. The
    columns (equal, in order across the width) by the fraction of the width
    at their centres, (i + 1/2)/n: the core from 1/4 to 3/4 inclusive, the
    walls' columns outside it."""
    vp, err = np.asarray(vp), np.asarray(err)
    f = width_fractions(len(vp))
    core = (f >= 0.5 - CORE_SHARE/2) & (f <= 0.5 + CORE_SHARE/2)
    wall = (f < WALL_SHARE) | (f > 1 - WALL_SHARE)
    (vc, ec), (vw, ew) = column_mean(vp, err, core), column_mean(vp, err, wall)
    return dict(core_vp=vc, core_vp_error=ec, wall_vp=vw, wall_vp_error=ew,
                core_up=vc > 2*ec, walls_down=vw < -2*ew,
                pattern=bool(vc > 2*ec and vw < -2*ew))


def wall_sides(values, err):
    """The means over the left (low x) and the right (high x) walls'
    columns, as core_annulus takes them together (the outer WALL_SHARE of
    the width on each side), errors combined in quadrature: (left, its
    error, right, its error). A bed whose circulation follows the mesh and
    not the physics rises along one wall and falls along the other."""
    values, err = np.asarray(values), np.asarray(err)
    f = width_fractions(len(values))
    return (column_mean(values, err, f < WALL_SHARE)
            + column_mean(values, err, f > 1 - WALL_SHARE))
