# -----------------------------------------------------------------------------
# scaledmppic.studies.walllean: does a study's bed lean to one wall, and the
# same way in every seed? (validation/wallLean)
#
# A bed that is symmetric about its centre plane, run from packed beds that
# differ only in their random jitter (the seeds), has no reason to be denser
# or to descend faster along one wall than the other: across seeds such a
# lean should take either sign. When every seed of a run leans the same way,
# each beyond twice its error, something that is not symmetric sets it; on
# the bubbling beds that was the mesh (doc/physics.md section 3).
#
# From the kept results (result.json) of sweep-style reports (the reference
# studies, the n_p sweeps): for each run and each height of its lateral
# profiles, the right wall's outer quarter minus the left's (the columns
# runmeasures.wall_sides takes), in eps_s and v_p, their errors (the
# profiles' block errors, combined in quadrature); for each group of seeds
# (report, method, n_p, height) the seeds' mean lean and how many seeds
# lean its way beyond twice their error. Where a report has n_p 1 (the
# reference studies): each group's seed-mean lateral profiles against n_p
# 1's, as measured and with both made symmetric about the centre plane, so
# that what the lean does to the comparison shows.
# numpy; matplotlib for the picture. License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import csv
import math
import os

import numpy as np

from .. import runmeasures as rm
from ..bedstats import rms
from .reference import correlation, kept_results

RUN_COLUMNS = ['report', 'grid', 'model', 'n_p', 'delta_t', 'seed', 'height',
               'd_eps', 'd_eps_err', 'd_vp', 'd_vp_err']
GROUP_COLUMNS = ['report', 'grid', 'model', 'n_p', 'delta_t', 'height',
                 'seeds', 'd_eps', 'eps_same_way', 'd_vp', 'vp_same_way',
                 'one_way']


def run_leans(result):
    """Right minus left of one kept result, at each height of its lateral
    profiles: a list of dicts (height, d_eps, d_eps_err, d_vp, d_vp_err)."""
    out = []
    for prof in result.get('lateral') or []:
        row = dict(height=prof['height'])
        for q, key in (('eps', 'eps'), ('vp', 'vp')):
            left, el, right, er = rm.wall_sides(prof[key], prof[key + '_error'])
            row['d_' + q] = right - left
            row['d_%s_err' % q] = math.hypot(el, er)
        out.append(row)
    return out


def same_way(values, errors):
    """How many of the leans have the sign of their mean and lie beyond
    twice their error."""
    sign = np.sign(np.mean(values))
    return int(sum(1 for v, e in zip(values, errors)
                   if np.sign(v) == sign and abs(v) > 2*e))


def kept(report):
    """A report folder's finished kept results with lateral profiles."""
    return [r for r in kept_results(report)
            if r.get('outcome') == 'ok' and r.get('lateral')]


def read(report):
    """The per-run rows of a report folder's kept results."""
    rows = []
    name = os.path.basename(os.path.normpath(report))
    for r in kept(report):
        for lean in run_leans(r):
            rows.append(dict(report=name, grid=r.get('grid', ''),
                             model=r['model'], n_p=r['n_p'],
                             delta_t=r.get('delta_t') or 'adaptive',
                             seed=r.get('seed', 1), **lean))
    return rows


GROUP = ('report', 'grid', 'model', 'n_p', 'delta_t', 'height')


def group_key(r):
    return tuple(r[c] for c in GROUP)


def groups(rows):
    """One row per (report, grid, model, n_p, step, height), in order of
    report, grid, method and n_p: the seeds' mean leans and how many seeds lean that way
    beyond twice their error; one_way when every one of two or more seeds
    does, in v_p or in eps_s."""
    keys = sorted(set(map(group_key, rows)),
                  key=lambda k: (k[0], k[1], k[2], k[3], str(k[4]), k[5]))
    out = []
    for k in keys:
        g = [r for r in rows if group_key(r) == k]
        n = len(g)
        eps = same_way([r['d_eps'] for r in g], [r['d_eps_err'] for r in g])
        vp = same_way([r['d_vp'] for r in g], [r['d_vp_err'] for r in g])
        out.append(dict(zip(GROUP, k),
                        seeds=n,
                        d_eps=float(np.mean([r['d_eps'] for r in g])),
                        eps_same_way=eps,
                        d_vp=float(np.mean([r['d_vp'] for r in g])),
                        vp_same_way=vp,
                        one_way=bool(n >= 2 and (eps == n or vp == n))))
    return out


AGAINST_COLUMNS = ['report', 'model', 'n_p', 'delta_t', 'seeds',
                   'vp_error', 'vp_error_symmetric', 'vp_correlation',
                   'vp_correlation_symmetric', 'eps_error',
                   'eps_error_symmetric']


def symmetric(profile):
    """The part of a profile that is the same at both walls, (f(x) +
    f(width - x))/2: what is left without a lean to one side."""
    p = np.asarray(profile, dtype=float)
    return (p + p[::-1])/2


def against_np1(report):
    """Does the lean matter to a comparison with n_p 1? For each group of
    seeds (method, n_p, step) of a report that has n_p 1: the rms
    difference and the correlation of the seeds' mean lateral profiles with
    n_p 1's seeds' mean, averaged over the heights, as measured and with
    both profiles symmetric (no lean in either)."""
    results = kept(report)
    name = os.path.basename(os.path.normpath(report))
    by = {}
    for r in results:
        by.setdefault((r['model'], r['n_p'], r.get('delta_t') or 'adaptive'),
                      []).append(r)
    ref = [r for r in results if r['n_p'] == 1]
    if not ref:
        return []

    def mean_profile(runs, i, key, sym):
        m = np.mean([r['lateral'][i][key] for r in runs], axis=0)
        return symmetric(m) if sym else m

    heights = range(len(ref[0]['lateral']))
    out = []
    for (model, n_p, dt), runs in sorted(by.items(), key=lambda kv: (
            kv[0][0], kv[0][1], str(kv[0][2]))):
        if n_p == 1:
            continue
        row = dict(report=name, model=model, n_p=n_p, delta_t=dt,
                   seeds=len(runs))
        for key in ('vp', 'eps'):
            for sym, tail in ((False, ''), (True, '_symmetric')):
                a = [mean_profile(runs, i, key, sym) for i in heights]
                b = [mean_profile(ref, i, key, sym) for i in heights]
                row['%s_error%s' % (key, tail)] = float(np.mean(
                    [rms(x - y) for x, y in zip(a, b)]))
                if key == 'vp':     # (nan where a profile is flat)
                    c = [correlation(x, y) for x, y in zip(a, b)]
                    row['vp_correlation' + tail] = float(np.mean(
                        [np.nan if v is None else v for v in c]))
        out.append(row)
    return out


def write_csv(path, columns, rows):
    with open(path, 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=columns, extrasaction='ignore')
        w.writeheader()
        for r in rows:
            w.writerow({c: ('%.5g' % r[c] if isinstance(r[c], float) else r[c])
                        for c in columns})


def plot(path, rows):
    """The seeds' v_p lean against n_p, one panel per report and height,
    one line per method, each seed a dot."""
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        return None
    panels = []
    for r in rows:
        if (r['report'], r['height']) not in panels:
            panels.append((r['report'], r['height']))
    fig, axes = plt.subplots(1, len(panels), figsize=(4.2*len(panels), 3.6),
                             squeeze=False)
    for ax, (rep, h) in zip(axes[0], panels):
        # the scaled dots a little to the right of the classic ones
        for model, colour, shift in (('none', 'tab:blue', 1/1.06),
                                     ('similarity', 'tab:red', 1.06)):
            sel = [r for r in rows if (r['report'], r['height'], r['model'])
                   == (rep, h, model)]
            if not sel:
                continue
            ax.errorbar([r['n_p']*shift for r in sel],
                        [1e3*r['d_vp'] for r in sel],
                        yerr=[2e3*r['d_vp_err'] for r in sel], fmt='o',
                        color=colour, ms=3, alpha=0.8,
                        label='classic' if model == 'none' else 'scaled')
        ax.axhline(0, color='grey', lw=0.8)
        ax.set_xscale('log')
        ax.set_title('%s, h = %g m' % (rep, h), fontsize=9)
        ax.set_xlabel('n_p')
        ax.set_ylabel('v_p right - left wall, mm/s (bars: 2 errors)')
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
    return path


def run(a):
    """validation/wallLean: what the command does with its options a."""
    rows = []
    for report in a.of:
        got = read(report)
        if not got:
            raise SystemExit('wallLean: no kept result with lateral profiles '
                             'under %s/runs/*/*/result.json' % report)
        rows += got
    os.makedirs(a.out, exist_ok=True)
    g = groups(rows)
    write_csv(os.path.join(a.out, 'runs.csv'), RUN_COLUMNS, rows)
    write_csv(os.path.join(a.out, 'summary.csv'), GROUP_COLUMNS, g)
    print('%-22s %-7s %-10s %5s %9s %6s %5s %8s %4s %9s %4s %s'
          % ('report', 'grid', 'method', 'n_p', 'step, s', 'h, m', 'seeds',
             'd eps_s', 'same', 'd v_p mm/s', 'same', 'one way'))
    for r in g:
        print('%-22s %-7s %-10s %5d %9s %6g %5d %+8.4f %4d %+9.2f %4d %s'
              % (r['report'], r['grid'], r['model'], r['n_p'], r['delta_t'],
                 r['height'], r['seeds'],
                 r['d_eps'], r['eps_same_way'], 1e3*r['d_vp'],
                 r['vp_same_way'], 'yes' if r['one_way'] else ''))
    against = [row for report in a.of for row in against_np1(report)]
    written = [os.path.join(a.out, 'runs.csv'),
               os.path.join(a.out, 'summary.csv')]
    if against:
        written.append(os.path.join(a.out, 'against-np1.csv'))
        write_csv(written[-1], AGAINST_COLUMNS, against)
        print('\nAgainst n_p 1 (seed-mean profiles, mean over the heights), '
              'as measured / both made symmetric:')
        print('%-28s %-10s %5s %9s %17s %15s %17s'
              % ('report', 'method', 'n_p', 'step, s', 'v_p error, mm/s',
                 'v_p correlation', 'eps_s error'))
        for r in against:
            print('%-28s %-10s %5d %9s %8.1f / %6.1f %+6.2f / %+6.2f '
                  '%7.4f / %7.4f'
                  % (r['report'], r['model'], r['n_p'], r['delta_t'],
                     1e3*r['vp_error'], 1e3*r['vp_error_symmetric'],
                     r['vp_correlation'], r['vp_correlation_symmetric'],
                     r['eps_error'], r['eps_error_symmetric']))
    picture = plot(os.path.join(a.out, 'wall-lean.png'), rows)
    if picture:
        written.append(picture)
    print('wrote %s' % ', '.join(written))
