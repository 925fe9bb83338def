# -----------------------------------------------------------------------------
# scaledmppic.studies.gridstudy: which grids need the EMMS/bubbling drag's sub-grid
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
import csv
import datetime
import math
import os
import re
import sys

import numpy as np

from .. import ROOT
from ..bedstats import rms
from ..commands import UsageError
from ..foamio import dict_number
from ..runmeasures import core_annulus
from . import sweep
from ..foamio import particle_diameter
from ..runmeasures import standard_error
from ..seedstats import BED_EPS    # a row of the bed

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


# -----------------------------------------------------------------------------
# validation/gridStudy
# -----------------------------------------------------------------------------
HERE = os.path.join(ROOT, 'validation')

# bed 1: the paper's grid (70 x 500) and coarser ones down to 20 mm cells
GRIDS = {'1': ['7x50', '14x100', '28x200', '56x400', '70x500']}


def summarize(a, results, width, d_p):
    """One row per run (SUMMARY), the reference first found."""
    finest = max(a.grids, key=lambda g: parse_grid(g)[0])
    ref = results.get((finest, 'Hd1'))
    ref_ok = ref is not None and ref['outcome'] == 'ok'
    d_bubble = ref.get('bubble_diameter_median') if ref_ok else None
    rows = []
    for g in a.grids:
        nx, _ = parse_grid(g)
        cell = width/nx
        for drag in a.drags:
            r = results.get((g, drag))
            if r is None:
                continue
            row = dict(grid=g, cell_m=cell, cell_over_dp=cell/d_p,
                       cell_over_bubble=cell/d_bubble if d_bubble else None,
                       drag=drag, outcome=r['outcome'],
                       wall_s_per_sim_s=r.get('wall_per_simulated_s'),
                       bubble_diameter_median=r.get('bubble_diameter_median'))
            if r['outcome'] == 'ok' and 'axial_blocks' in r:
                tests = [(L['height'], core_annulus(L['vp'], L['vp_error']))
                         for L in r['lateral']]
                row['core_annulus'] = tests
                # the heights at which the pattern is there (machine-readable)
                row['core_annulus_heights'] = ' '.join(
                    '%g' % h for h, t in tests if t['pattern'])
                row.update(bed_height=r['bed_height'],
                           bed_height_error=r['bed_height_error'],
                           pressure_frequency=r['pressure_frequency'],
                           pressure_rms=r['pressure_rms'])
                if ref_ok and (g, drag) != (finest, 'Hd1'):
                    row.update(errors(r, ref))
            rows.append(row)
    return rows, finest, ref_ok, d_bubble


def fmt(x, f='%.4f'):
    return '' if x is None else f % x


def plot(rows, results, a, path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(14, 4.2))
    for drag, style in zip(a.drags, ('o-', 's--', '^:')):
        mine = [r for r in rows if r['drag'] == drag]
        e = [r for r in mine if r.get('error_axial') is not None]
        if e:
            ax[0].errorbar([r['cell_over_dp'] for r in e],
                           [r['error_axial'] for r in e],
                           yerr=[r['error_axial_noise'] for r in e],
                           fmt=style, capsize=3,
                           label=DRAGS[drag][0])
        h = [r for r in mine if r.get('bed_height') is not None]
        if h:
            ax[1].errorbar([r['cell_over_dp'] for r in h],
                           [r['bed_height'] for r in h],
                           yerr=[2*r['bed_height_error'] for r in h],
                           fmt=style, capsize=3,
                           label=DRAGS[drag][0])
        for g in a.grids:
            r = results.get((g, drag))
            if r and r['outcome'] == 'ok' and 'axial_blocks' in r:
                prof = np.mean(r['axial_blocks'], axis=0)
                z = (np.arange(len(prof)) + 0.5)/len(prof)*a.height
                ax[2].plot(prof, z, style[1:] or '-', lw=1,
                           label='%s %s' % (g, drag))
    cells = sorted({r['cell_over_dp'] for r in rows})
    for x in ax[:2]:
        x.set_xscale('log')
        x.set_xticks(cells)
        x.set_xticklabels(['%.0f' % c for c in cells])
        x.minorticks_off()
    ax[0].set_xlabel('cell size / d_p')
    ax[0].set_ylabel('axial eps_s rms error vs finest (bars: noise)')
    ax[1].set_xlabel('cell size / d_p')
    ax[1].set_ylabel('mean bed height (m; bars: 2 block errors)')
    ax[2].set_xlabel('eps_s (width average)')
    ax[2].set_ylabel('z (m)')
    ax[2].set_ylim(0, a.height*0.8)
    for x in ax[:2]:
        x.legend(fontsize=8)
    ax[2].legend(fontsize=6)
    fig.suptitle('grid study: bed %s, %s, n_p %d, %g s (averages from %g s)'
                 % (a.bed, a.model, a.np, a.time, a.statsFrom))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def report_lines(a, rows, finest, ref_ok, d_bubble, d_p, missing,
                 ref_ranks=None):
    lines = ['# Grid study: which grids need the sub-grid drag', '',
             'Written by `validation/gridStudy` on %s: bed %s, %s, n_p %d, '
             '%g s from the packed bed with averages over %g-%g s (5 time '
             'blocks), snapshots every %g s, the adaptive step, one rank per '
             'run; d_p %g m. Drags: %s. Reference: %s with H_d = 1.'
             % (datetime.date.today().isoformat(), a.bed, a.model, a.np,
                a.time, a.statsFrom, a.time, a.sample, d_p,
                '; '.join('`%s` %s' % (d, DRAGS[d][0])
                          for d in a.drags), finest), '']
    if a.reference_source:
        lines += ['The reference is the run of `validation/fullGrid` '
                  '(`%s`: the same bed, model, n_p, grid, duration and '
                  'window, on %s ranks; its wall time is of those ranks).'
                  % (a.reference_source, ref_ranks), '']
    if missing:
        lines += ['Not yet run (the same command continues the study): %s.'
                  % ', '.join('%s %s' % m for m in missing), '']
    if not ref_ok:
        lines += ['The reference run is not complete: no errors yet.', '']
    elif d_bubble:
        lines += ['The reference\'s median bubble diameter: %.3f m (%.0f d_p).'
                  % (d_bubble, d_bubble/d_p), '']
    lines += ['| grid | cell / d_p | cell / bubble | drag | outcome | axial '
              'error | noise | interior: error, bias (noise) | lateral eps_s '
              '| lateral v_p (m/s) | bed height (m) | pressure frequency (Hz) '
              '| wall s per sim s | core-annulus: core v_p, walls v_p (m/s) |',
              '|---|---|---|---|---|---|---|---|---|---|---|---|---|---|']
    for r in rows:
        ca = '; '.join('%g m: %+.3f +- %.3f, %+.3f +- %.3f%s' % (
            h, t['core_vp'], t['core_vp_error'], t['wall_vp'],
            t['wall_vp_error'], ' (pattern)' if t['pattern'] else '')
            for h, t in r.get('core_annulus', []))
        interior = ('' if r.get('error_axial_interior') is None else
                    '%.4f, %+.4f (%.4f)' % (r['error_axial_interior'],
                                            r['bias_axial_interior'],
                                            r['error_axial_interior_noise']))
        lines.append('| %s | %.0f | %s | %s | %s | %s | %s | %s | %s | %s | %s '
                     '| %s | %s | %s |' % (
                         r['grid'], r['cell_over_dp'],
                         fmt(r.get('cell_over_bubble'), '%.2f'), r['drag'],
                         r['outcome'], fmt(r.get('error_axial')),
                         fmt(r.get('error_axial_noise')), interior,
                         fmt(r.get('error_lateral_eps')),
                         fmt(r.get('error_lateral_vp')),
                         fmt(r.get('bed_height'), '%.3f'),
                         fmt(r.get('pressure_frequency'), '%.2f'),
                         fmt(r.get('wall_s_per_sim_s'), '%.0f'), ca))
    threshold, verdicts = drag_rule(rows)
    if verdicts:
        lines += ['', '## The rule', '',
                  'Per grid, H_d = 1 against the two-phase H_d by the axial '
                  'error (a difference counts beyond the two runs\' noises '
                  'combined): ' + '; '.join('%.0f d_p: %s' % v
                                            for v in verdicts) + '.', '']
        if threshold is None:
            lines.append('The two-phase H_d is not closer beyond the noise on '
                         'the coarsest grid measured: H_d = 1 on every grid '
                         'up to %.0f d_p.' % max(c for c, _ in verdicts))
        else:
            lines.append('The two-phase H_d is closer beyond the noise on the '
                         'grids from %.0f d_p up: H_d = 1 below, the two-phase '
                         'H_d from there on.' % threshold)
    lines += ['', 'The core-annulus test of `validation/fullGrid` at each '
              'height: v_p over the central half and over the quarter next to '
              'each wall, with block errors; the pattern is there when the '
              'core rises and the walls fall, each beyond twice its error.',
              '', 'Everything in `summary.csv`; `grid.png`: the axial error and '
              'the bed height against the cell size, and the axial profiles.',
              '']
    return lines




def run(a):
    """validation/gridStudy: what the command does with its options a."""
    if a.grids is None and a.bed not in GRIDS:
        raise UsageError('-grids: give the grids of bed %s (e.g. -grids 10x60 '
                 '20x120)' % a.bed)
    a.grids = a.grids or GRIDS[a.bed]
    for g in a.grids:
        try:
            parse_grid(g)
        except ValueError as e:
            raise UsageError('-grids: %s' % e)
    for d in a.drags:
        if d not in DRAGS:
            raise UsageError('-drags %s: not one of %s' % (d, ' '.join(
                DRAGS)))
    if len(a.grids) < 2:
        raise UsageError('-grids: give at least two grids (the finest is the '
                 'reference)')
    if 'Hd1' not in a.drags:
        raise UsageError('-drags: Hd1 is needed (the reference is the finest grid '
                 'with H_d = 1)')
    if not 0 <= a.statsFrom < a.time:
        raise UsageError('-statsFrom must lie in [0, -time)')
    if a.np < 1:
        raise UsageError('-np needs a positive whole number')
    if sweep.budget_error(a.jobs, a.hours):
        raise UsageError(sweep.budget_error(a.jobs, a.hours))
    out = a.out or os.path.join(HERE, 'report', 'grid')
    tutorial = sweep.tutorial_dir(a.bed)
    settings = os.path.join(tutorial, 'system', 'caseSettings')
    width = dict_number(settings, 'width')
    a.height = dict_number(settings, 'height')
    try:
        d_p = particle_diameter(tutorial)
    except ValueError as e:
        sys.exit('gridStudy: %s' % e)

    runs = {}
    for g in sorted(a.grids, key=lambda g: np.prod(parse_grid(g))):
        nx, ny = parse_grid(g)
        for drag in a.drags:
            runs[(g, drag)] = sweep.Run(
                a.runs, a.bed, 'quick', nx, ny, a.model, a.np, a.time,
                a.statsFrom, a.sample, None, suffix='-' + drag,
                keep=os.path.join(out, 'runs'), heights=a.heights, tag=drag,
                prepare=lambda case, d=drag: set_drag(case, d))
    finest = max(a.grids, key=lambda g: parse_grid(g)[0])
    reference, a.reference_source = None, None
    if a.reference != 'run':
        path = a.reference or os.path.join(HERE, 'report',
                                           'fullgrid-bed' + a.bed,
                                           'result.json')
        if a.reference or os.path.exists(path):
            reference, why = fullgrid_reference(path, dict(
                bed=a.bed, model=a.model, n_p=a.np, grid=finest,
                end_time=a.time, stats_from=a.statsFrom))
            if reference is None and a.reference:
                raise UsageError('-reference: %s' % why)
            elif reference is None:
                print('gridStudy: %s: not the reference (%s); the finest '
                      'grid with H_d 1 is run' % (path, why))
            else:
                del runs[(finest, 'Hd1')]
                a.reference_source = os.path.relpath(path, ROOT)
                print('gridStudy: the reference (%s H_d 1) from %s'
                      % (finest, a.reference_source))
    todo = [] if a.reportOnly else [r for r in runs.values() if not r.done()]
    for r in todo:
        r.side_by_side = a.jobs
    print('gridStudy: %d runs, %d done, %d to run, %d side by side; raw runs '
          'in %s' % (len(runs), sum(r.done() for r in runs.values()),
                     len(todo), a.jobs, a.runs), flush=True)
    interrupted = sweep.run_all(todo, a.jobs, a.hours)

    results = {key: sweep.add_bubbles(r) for key, r in runs.items()
               if r.done()}
    if reference is not None:
        results[(finest, 'Hd1')] = reference
    missing = [key for key in runs if key not in results]
    if not results:
        print('gridStudy: no completed run yet')
        return 130 if interrupted else 0
    rows, finest, ref_ok, d_bubble = summarize(a, results, width, d_p)
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, 'summary.csv'), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=SUMMARY,
                           extrasaction='ignore')
        w.writeheader()
        w.writerows(rows)
    plot(rows, results, a, os.path.join(out, 'grid.png'))
    lines = report_lines(a, rows, finest, ref_ok, d_bubble, d_p, missing,
                         (reference or {}).get('ranks'))
    with open(os.path.join(out, 'report.md'), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    for r in rows:
        print('gridStudy: %s %-10s %s: axial error %s (noise %s), bed %s m'
              % (r['grid'], r['drag'], r['outcome'],
                 fmt(r.get('error_axial')), fmt(r.get('error_axial_noise')),
                 fmt(r.get('bed_height'), '%.3f')))
    print('gridStudy: report in %s (%d of %d runs complete)'
          % (out, len(results), len(runs) + (reference is not None)))
    return 130 if interrupted else 0
