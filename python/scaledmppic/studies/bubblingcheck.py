# -----------------------------------------------------------------------------
# scaledmppic.studies.bubblingcheck: what validation/bubblingCheck does (its header lists the
# options and what it writes).
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import argparse
import json
import os
import re
import sys

import numpy as np

from .. import bubbles, coalescence, twophase
from ..runmeasures import gas_density
from ..foamio import (read_internal, grid_indices, case_setting,
                      time_dirs, dict_number, read_dat, particle_diameter)

# the voidage at minimum fluidization of U_mf for the correlation (the
# tutorials' assumption, doc/physics.md section 5)
EPS_MF = 0.45
# how unevenly the snapshots may be spaced, as a share of their mean
# spacing: a fixed step that does not divide the write interval writes up
# to a step late (3.29e-4 s of 0.05 s: 0.7%); a missing snapshot is 100%
SPACING_TOLERANCE = 0.02

def grid(case):
    C = read_internal(os.path.join(case, '0', 'C'))
    nx, ny = int(case_setting(case, 'nx')), int(case_setting(case, 'ny'))
    width, height = case_setting(case, 'width'), case_setting(case, 'height')
    ix, iy = grid_indices(C, 0, 0, width, height, nx, ny)
    xs = (np.arange(nx) + 0.5)*width/nx
    ys = (np.arange(ny) + 0.5)*height/ny
    return xs, ys, np.array(ix), np.array(iy)


def eps_field(case, t, shape, ix, iy):
    g = np.zeros(shape)
    g[iy, ix] = 1 - np.array(read_internal(os.path.join(case, t, 'alpha.air'),
                                           len(ix)))
    return g




def snapshots(case, t0, t1):
    """The eps_s snapshots written in [t0, t1] (row 0 at the bottom), their
    spacing, the cell height and the last snapshot's time; ValueError when
    there are fewer than 3 or they are not equally spaced."""
    xs, ys, ix, iy = grid(case)
    times = [(float(t), t) for t in time_dirs(case, t0)
             if float(t) <= t1 + 1e-9
             and os.path.exists(os.path.join(case, t, 'alpha.air'))]
    if len(times) < 3:
        raise ValueError('%d eps_s snapshots in [%g, %g] s in %s; at least 3 '
                         'are needed' % (len(times), t0, t1, case))
    dt = snapshot_spacing([t for t, _ in times])
    snaps = [eps_field(case, t, (len(ys), len(xs)), ix, iy) for _, t in times]
    return snaps, dt, float(ys[1] - ys[0]), times[-1][0]


def snapshot_spacing(times):
    """The mean spacing of the snapshot times; ValueError when they are not
    equally spaced within SPACING_TOLERANCE of it."""
    dts = np.diff(times)
    if dts.max() - dts.min() > SPACING_TOLERANCE*dts.mean():
        raise ValueError('the snapshots are not equally spaced in [%g, %g] s '
                         '(%g to %g s apart)' % (times[0], times[-1],
                                                 dts.min(), dts.max()))
    return float(dts.mean())


def track_snapshots(snaps, dt, dy):
    """scaledmppic.bubbles.track's figures with the snapshots' spacing, the
    pairs' stride (bubbles.pair_stride) and the slowest rise counted: a
    cell or more per pair."""
    stride = bubbles.pair_stride(dt, dy)
    res = bubbles.track(snaps, dt=dt, cell=dy, stride=stride)
    res['snapshot_interval_s'] = dt
    res['rise_threshold_m_s'] = bubbles.MIN_RISE*dy/(stride*dt)
    res['pairing_limit_m_s'] = bubbles.pairing_limit(dt, dy, stride)
    return res


def tracked(case, t0, t1):
    """The tracked bubbles' figures over [t0, t1] (track_snapshots);
    ValueError as snapshots()."""
    snaps, dt, dy, _ = snapshots(case, t0, t1)
    return track_snapshots(snaps, dt, dy)


def bubble_size_correlation(case, coal):
    """What Darton et al. (1977) give at the bands' mid-heights for this
    case: its inlet velocity, and U_mf of its drag at EPS_MF
    (scaledmppic.twophase)."""
    rho_g = gas_density(case)
    nu = dict_number(os.path.join(case, 'constant', 'transportProperties'),
                     'nu')
    u = case_setting(case, 'inletVelocity')
    p = argparse.Namespace(
        rhoG=rho_g, muG=nu*rho_g, d=particle_diameter(case), Ug=u,
        rhoP=dict_number(os.path.join(case, 'constant', 'cloudProperties'),
                         'rho0'), epsMf=EPS_MF, n=2.7)
    u_mf = twophase.u_mf(p)
    heights = coal.get('band_mid_heights_m', [])
    return dict(name='Darton et al. (1977), porous plate (A_0 = 0)',
                u=u, u_mf=u_mf, eps_mf=EPS_MF,
                d_by_band=[coalescence.darton(u, u_mf, h) for h in heights])


def coalescence_lines(coal, corr):
    """The coalescence figures and the correlation, for a reader."""
    def cm(values):
        return ' '.join('-' if v is None else '%.1f' % (100*v) for v in values)
    lines = ['bubbles by fifth of the bed    %s (bottom to top)'
             % ' '.join(map(str, coal['band_bubbles'])),
             'median diameter by fifth, cm   %s' % cm(coal['bubble_d_by_band']),
             'central-half share by fifth    %s' % ' '.join(
                 '-' if v is None else '%.2f' % v
                 for v in coal['central_share_by_band'])]
    if corr['d_by_band']:
        lines.append('%s, U_mf %.3g m/s (eps_mf %g): %s cm'
                     % (corr['name'], corr['u_mf'], corr['eps_mf'],
                        cm(corr['d_by_band'])))
    lines.append('bubbles grow with height       %s (top over bottom %s, '
                 'in %s of the resamples above 1)'
                 % (coal['grows'], '-' if coal['growth_ratio'] is None
                    else '%.2f' % coal['growth_ratio'],
                    '-' if coal['growth_confidence'] is None
                    else '%.2f' % coal['growth_confidence']))
    return lines


def run(a):
    """validation/bubblingCheck: what the command does with its options a."""
    case = a.case
    t0 = case_setting(case, 'statsStart') if a.t0 is None else a.t0
    try:
        snaps, dt, dy, t_end = snapshots(case, t0, a.t1)
    except ValueError as e:
        sys.exit('bubblingCheck: %s' % e)
    # the case by its folder's name: the figures are committed with reports,
    # which name no path of the machine they were made on
    res = dict(case=os.path.basename(os.path.abspath(case)), from_s=t0,
               to_s=t_end)
    res.update(track_snapshots(snaps, dt, dy))
    rise = bubbles.typical_rise(dy)
    if res['pairing_limit_m_s'] < rise:
        print('bubblingCheck: warning: snapshots %g s apart on %.3g m cells '
              'pair the smallest bubbles only up to %.3g m/s, slower than '
              'such a bubble rises (about %.3g m/s): rising bubbles are lost; '
              'write snapshots at most %.3g s apart'
              % (dt, dy, res['pairing_limit_m_s'], rise,
                 dt*res['pairing_limit_m_s']/rise), file=sys.stderr)
    heights = [(bubbles.surface_row(g) + 1)*dy for g in snaps]
    res['mean_bed_height_m'] = float(np.mean(heights))
    res['coalescence'] = coalescence.measure(snaps, cell=float(dy))
    res['correlation'] = bubble_size_correlation(case, res['coalescence'])

    # all parts of a continued run (a restart writes a folder of its own)
    tab = read_dat(case, 'inletPressure')
    if 'areaAverage(p)' not in tab:
        sys.exit('bubblingCheck: %s: no areaAverage(p) in postProcessing/'
                 'inletPressure' % case)
    tt, p = np.array(tab['Time']), np.array(tab['areaAverage(p)'])
    keep = (tt >= t0) & (tt <= a.t1 + 1e-9)
    tt, p = tt[keep], p[keep]
    w = 0.05
    edges = np.arange(tt[0], tt[-1] + 1e-12, w)
    pw = np.array([p[(tt >= e) & (tt < e + w)].mean() for e in edges[:-1]])
    share, p95, pvalue = bubbles.red_noise_test(pw, w)
    res.update(pressure_windows=len(pw), pressure_band_share=share,
               red_noise_band_share_95=p95, pressure_band_p_value=pvalue,
               pressure_rms_Pa=float(pw.std()*gas_density(case)))
    bed = os.path.join(case, 'system', 'packedBedDict')
    res['static_bed_m'] = dict_number(bed, 'bedHeight')
    # the solids' weight per area (the gas carries it in a fluidized bed)
    rho_p = dict_number(os.path.join(case, 'constant', 'cloudProperties'),
                        'rho0')
    g = np.array(re.search(r'^\s*value\s+\(([^)]*)\)', open(os.path.join(
        case, 'constant', 'g')).read(), re.M).group(1).split(), float)
    res['bed_weight_Pa'] = float(res['static_bed_m']*dict_number(bed, 'alphaS')
                                 * rho_p*np.linalg.norm(g))
    res['mean_inlet_pressure_Pa'] = float(p.mean()*gas_density(case))
    for k, v in res.items():
        if not isinstance(v, dict):
            print('%-30s %s' % (k, v))
    for line in coalescence_lines(res['coalescence'], res['correlation']):
        print(line)
    if a.json:
        with open(a.json, 'w') as f:
            json.dump(res, f, indent=1)
    sys.exit(0 if res['bubbling'] else 1)
