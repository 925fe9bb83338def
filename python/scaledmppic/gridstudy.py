# -----------------------------------------------------------------------------
# scaledmppic.gridstudy: which grids need the EMMS/bubbling drag's sub-grid
# correction (validation/gridStudy).
#
# The runs: one bed, one n_p and one method on a series of grids, each with
# H_d = 1 (plain Ergun/Wen-Yu, the tutorials' setting) and with the
# two-phase H_d of the tutorial's constant/HdTwoPhase (bin/HdTwoPhase). The
# reference: the finest grid with H_d = 1 (its cells resolve the bubbles,
# where a sub-grid correction has nothing left to correct).
#
# Comparing grids: the reference's profiles are averaged onto the coarser
# run's rows (axial) and columns (lateral) with the overlap of the cells as
# weights (the grids span the same box in equal cells), so that each
# coarse cell is compared with the fine cells it covers. The axial error:
# the rms over the bed rows (reference eps_s above BED_EPS) of the
# difference of the window means; its noise: the rms of the two block
# errors combined (the reference's from its own blocks averaged onto the
# coarse rows). Lateral eps_s and v_p the same way at each height (the
# reference's block errors averaged with the same weights: an upper bound,
# as neighbouring columns are correlated); the bed height and the inlet
# pressure's dominant frequency and rms as absolute differences with their
# block errors combined. The bed surface dominates the axial error (it is
# where the profile is steep), so it is also given over the interior alone,
# the rows between INTERIOR of the reference's bed height: its rms and its
# mean, signed (positive: the run's emulsion denser than the reference's).
# Needs numpy (Debian's python3). License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import math
import os
import re

import numpy as np

from .reference import rms
from .runmeasures import standard_error

BED_EPS = 0.02          # a row of the bed: reference eps_s above this
INTERIOR = (0.1, 0.8)   # the interior rows: these shares of the bed height
# the drags compared: H_d model dictionaries of constant/cloudProperties
DRAGS = {
    'Hd1': ('H_d = 1 (Ergun/Wen-Yu)',
            'type            constant;\n            value           1;'),
    'HdTwoPhase': ('two-phase H_d', '#include "HdTwoPhase"'),
}
SUMMARY = ['grid', 'cell_m', 'cell_over_dp', 'cell_over_bubble', 'drag',
           'error_axial', 'error_axial_noise', 'error_axial_interior',
           'bias_axial_interior', 'error_axial_interior_noise',
           'error_lateral_eps',
           'error_lateral_vp', 'bed_height', 'bed_height_error',
           'error_height', 'error_height_noise', 'pressure_frequency',
           'error_pressure_frequency', 'error_pressure_frequency_noise',
           'pressure_rms', 'error_pressure_rms', 'bubble_diameter_median',
           'core_annulus_heights', 'wall_s_per_sim_s', 'outcome']


def set_drag(case, drag):
    """Set the H_d model of the EMMS/bubbling drag in a case's
    constant/cloudProperties to one of DRAGS (ValueError naming the file if
    it has no HdModel dictionary, or the drag if it is not one of DRAGS)."""
    if drag not in DRAGS:
        raise ValueError('drag %s: not one of %s' % (drag, ', '.join(DRAGS)))
    path = os.path.join(case, 'constant', 'cloudProperties')
    text = open(path).read()
    m = re.search(r'HdModel\s*\{[^{}]*\}', text)
    if not m:
        raise ValueError('%s: no HdModel dictionary (the EMMSBubbling drag\'s)'
                         % path)
    block = 'HdModel\n        {\n            %s\n        }' % DRAGS[drag][1]
    with open(path, 'w') as f:
        f.write(text[:m.start()] + block + text[m.end():])


def particle_diameter(case):
    """d_p of the initial bed's injection (constant/cloudProperties: its
    fixedValue size distribution; ValueError naming the file without it)."""
    path = os.path.join(case, 'constant', 'cloudProperties')
    m = re.search(r'fixedValueDistribution\s*\{\s*value\s+([-+0-9.eE]+)\s*;',
                  open(path).read())
    if not m:
        raise ValueError('%s: no fixedValueDistribution value (d_p)' % path)
    return float(m.group(1))


def parse_grid(token):
    """'28x200' -> (28, 200) (ValueError naming the token otherwise)."""
    m = re.fullmatch(r'(\d+)x(\d+)', token)
    if not m or min(int(m.group(1)), int(m.group(2))) < 1:
        raise ValueError('grid %s: give columns x rows, e.g. 28x200' % token)
    return int(m.group(1)), int(m.group(2))


def overlap_weights(n_from, n_to):
    """W (n_to x n_from): W @ v averages v, given on n_from equal cells of a
    span, onto n_to equal cells of the same span (weights: the overlap of a
    source cell with a target cell over the target cell's size)."""
    a = np.linspace(0.0, 1.0, n_from + 1)
    b = np.linspace(0.0, 1.0, n_to + 1)
    w = np.zeros((n_to, n_from))
    for i in range(n_to):
        lo, hi = b[i], b[i + 1]
        w[i] = np.clip(np.minimum(a[1:], hi) - np.maximum(a[:-1], lo), 0,
                       None)/(hi - lo)
    return w


def combined(a, b):
    return math.sqrt(a**2 + b**2)


def errors(run, ref):
    """A run's errors against the reference run, with their noise (dict);
    both are result.json dicts of completed runs (runmeasures' figures)."""
    ny = len(run['axial_block_error'])
    w = overlap_weights(len(ref['axial_block_error']), ny)
    ref_blocks = [w @ np.asarray(b) for b in ref['axial_blocks']]
    ref_axial, ref_err = np.mean(ref_blocks, axis=0), standard_error(
        ref_blocks)
    axial = np.mean(run['axial_blocks'], axis=0)
    bed = ref_axial > BED_EPS
    noise = np.hypot(np.asarray(run['axial_block_error']), ref_err)
    z = np.asarray(run['z'])
    inside = ((z >= INTERIOR[0]*ref['bed_height'])
              & (z <= INTERIOR[1]*ref['bed_height']))
    out = dict(
        error_axial=rms((axial - ref_axial)[bed]),
        error_axial_noise=rms(noise[bed]),
        error_axial_interior=rms((axial - ref_axial)[inside]),
        bias_axial_interior=float(np.mean((axial - ref_axial)[inside])),
        error_axial_interior_noise=rms(noise[inside]))
    wx = overlap_weights(len(ref['x']), len(run['x']))
    for key in ('eps', 'vp'):
        e, n = [], []
        for L, R in zip(run['lateral'], ref['lateral']):
            e.append(rms(np.asarray(L[key]) - wx @ np.asarray(R[key])))
            n.append(rms(np.hypot(np.asarray(L[key + '_error']),
                                  wx @ np.asarray(R[key + '_error']))))
        out['error_lateral_' + key] = float(np.mean(e))
        out['error_lateral_%s_noise' % key] = float(np.mean(n))
    for name, key in (('height', 'bed_height'),
                      ('pressure_frequency', 'pressure_frequency'),
                      ('pressure_rms', 'pressure_rms')):
        out['error_' + name] = abs(run[key] - ref[key])
        out['error_%s_noise' % name] = combined(run[key + '_error'],
                                                ref[key + '_error'])
    return out


def drag_rule(rows):
    """The rule the summary rows say, from the fine grids to the coarse
    ones: on each grid whether the two-phase H_d is closer to the reference
    than H_d = 1 by more than the noise of the difference (the two runs'
    noises combined), further by less than it (a tie), or worse beyond it.
    Returns (the smallest cell, in d_p, from which on the two-phase H_d is
    better on every coarser grid, or None; [(cell_over_dp, verdict)])."""
    by = {}
    for r in rows:
        if r.get('error_axial') is not None:
            by.setdefault(r['cell_over_dp'], {})[r['drag']] = r
    verdicts = []
    for c in sorted(by):
        pair = by[c]
        if 'Hd1' not in pair or 'HdTwoPhase' not in pair:
            continue
        one, two = pair['Hd1'], pair['HdTwoPhase']
        noise = combined(one['error_axial_noise'], two['error_axial_noise'])
        d = one['error_axial'] - two['error_axial']
        verdicts.append((c, 'two-phase better' if d > noise else
                         'H_d 1 better' if d < -noise else 'tie'))
    threshold = None
    for c, v in reversed(verdicts):
        if v != 'two-phase better':
            break
        threshold = c
    return threshold, verdicts


# what a validation/fullGrid result must share with the study to stand in
# for its finest run with H_d = 1 (result.json keys: the study's values)
REFERENCE_MATCH = ('bed', 'model', 'n_p', 'grid', 'end_time', 'stats_from')


def fullgrid_reference(path, want):
    """A validation/fullGrid result.json (path) as the study's reference
    run: (result in the study's form, None) if it is complete and matches
    want (a dict of REFERENCE_MATCH values), else (None, why not). Its cost
    is of its own ranks (result 'ranks'); its bubble size is bubblingCheck's
    over its averaging window."""
    import json
    try:
        res = json.load(open(path))
    except (OSError, ValueError) as e:
        return None, '%s: %s' % (path, e)
    differ = ['%s %s (the study: %s)' % (k, res.get(k), want[k])
              for k in REFERENCE_MATCH
              if not _same(res.get(k), want[k])]
    if differ:
        return None, '%s: %s' % (path, ', '.join(differ))
    if res.get('outcome') != 'ok' or 'axial_blocks' not in res:
        return None, '%s: not a completed run (outcome %s)' % (
            path, res.get('outcome'))
    out = dict(res)
    out['wall_per_simulated_s'] = res.get('cost', {}).get(
        'wall_per_simulated_s')
    bubbles = res.get('bubbling')
    if isinstance(bubbles, dict):
        out['bubble_diameter_median'] = bubbles.get('bubble_diameter_median')
        out['bubbling'] = bubbles.get('bubbling')
    out['source'] = path
    return out, None


def _same(a, b):
    if isinstance(b, float) or isinstance(a, float):
        try:
            return abs(float(a) - float(b)) <= 1e-9*max(1.0, abs(float(b)))
        except (TypeError, ValueError):
            return False
    return str(a) == str(b)
