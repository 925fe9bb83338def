# -----------------------------------------------------------------------------
# scaledmppic.studies.circulationstudy: what validation/circulationStudy does (its header lists the
# options and what it writes).
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import argparse
import csv
import datetime
import os
import re
import sys
import numpy as np
from . import gridstudy
from . import sweep
from ..foamio import dict_number
from ..runmeasures import core_annulus
from ..commands import UsageError
from .. import ROOT, twophase
from .. import modelsets as ms

HERE = os.path.join(ROOT, 'validation')

CAUSES = ('wallFriction', 'largerParticles')
GAS = dict(rhoG=1.2, muG=1.8e-5, epsMf=0.45, n=2.7)   # the tutorials' gas
SUMMARY = ['cause', 'grid', 'n_p', 'd_p', 'rho_p', 'wall_e', 'wall_mu',
           'outcome', 'bed_height', 'bed_height_error', 'pressure_rms',
           'bubble_diameter_median', 'core_annulus_heights',
           'wall_s_per_sim_s']


def u_mf(rho_p, d_p, u_g):
    return twophase.u_mf(argparse.Namespace(rhoP=rho_p, d=d_p, Ug=u_g, **GAS))


def density_keeping_umf(rho_p0, d_p0, d_p, u_g):
    """The particle density at which d_p has the U_mf of (rho_p0, d_p0)
    (bisection; U_mf grows with the density)."""
    want = u_mf(rho_p0, d_p0, u_g)
    lo, hi = 1.0 + GAS['rhoG'], 1e5
    for _ in range(100):
        mid = 0.5*(lo + hi)
        if u_mf(mid, d_p, u_g) < want:
            lo = mid
        else:
            hi = mid
    return 0.5*(lo + hi)


def set_particles(case, d_p, rho_p):
    """d_p (the initial bed's fixedValue size) and rho0 in
    constant/cloudProperties."""
    path = os.path.join(case, 'constant', 'cloudProperties')
    text = open(path).read()
    text, n1 = re.subn(r'(fixedValueDistribution\s*\{\s*value\s+)[^;]+;',
                       r'\g<1>%r;' % d_p, text)
    text, n2 = re.subn(r'(\brho0\s+)[^;]+;', r'\g<1>%.6g;' % rho_p, text)
    if n1 != 1 or n2 != 1:
        raise ValueError('%s: needs one fixedValueDistribution value and one '
                         'rho0' % path)
    open(path, 'w').write(text)




def run(a):
    """validation/circulationStudy: what the command does with its options a."""
    try:
        nx, ny = gridstudy.parse_grid(a.grid)
    except ValueError as e:
        raise UsageError('-grid: %s' % e)
    for c in a.causes:
        if c not in CAUSES:
            raise UsageError('-causes %s: not one of %s' % (c, ' '.join(CAUSES)))
    if not 0 <= a.restitution <= 1 or not 0 <= a.friction <= 1:
        raise UsageError('-restitution and -friction must lie in [0, 1]')
    if not a.dp > 0 or a.np < 1:
        raise UsageError('-dp needs a positive diameter (m), -np a positive whole '
                 'number')
    if not 0 <= a.statsFrom < a.time:
        raise UsageError('-statsFrom must lie in [0, -time)')
    if sweep.budget_error(a.jobs, a.hours):
        raise UsageError(sweep.budget_error(a.jobs, a.hours))
    out = a.out or os.path.join(HERE, 'report', 'circulation')
    tutorial = sweep.tutorial_dir(a.bed)
    try:
        d_p0 = gridstudy.particle_diameter(tutorial)
    except ValueError as e:
        sys.exit('circulationStudy: %s' % e)
    rho_p0 = dict_number(os.path.join(tutorial, 'constant', 'cloudProperties'),
                         'rho0')
    u_g = dict_number(os.path.join(tutorial, 'system', 'caseSettings'),
                      'inletVelocity')

    def run(tag, n_p, keep, prepare):
        return sweep.Run(a.runs, a.bed, 'quick', nx, ny, a.model, n_p, a.time,
                         a.statsFrom, a.sample, None, suffix='-' + tag,
                         keep=keep, heights=a.heights, tag=tag,
                         prepare=prepare)

    def hd1(case):
        gridstudy.set_drag(case, 'Hd1')

    # what each run is: cause -> (Run, n_p, d_p, rho_p, e, mu)
    runs = {'baseline': (run('Hd1', a.np, a.baseline, hd1), a.np, d_p0,
                         rho_p0, 1.0, 0.0)}
    if 'wallFriction' in a.causes:
        def friction(case):
            hd1(case)
            ms.set_walls(case, a.restitution, a.friction)
        runs['wallFriction'] = (run('wallFriction', a.np,
                                    os.path.join(out, 'runs'), friction),
                                a.np, d_p0, rho_p0, a.restitution, a.friction)
    if 'largerParticles' in a.causes:
        rho_p = density_keeping_umf(rho_p0, d_p0, a.dp, u_g)
        n_p = max(1, int(round(a.np*(d_p0/a.dp)**3)))

        def larger(case):
            hd1(case)
            set_particles(case, a.dp, rho_p)
        runs['largerParticles'] = (run('dp%g' % a.dp, n_p,
                                       os.path.join(out, 'runs'), larger),
                                   n_p, a.dp, rho_p, 1.0, 0.0)
        print('circulationStudy: d_p %g m at rho_p %.4g kg/m3 keeps U_mf '
              '%.4g m/s (d_p %g m, rho_p %g); n_p %d keeps the parcel volume'
              % (a.dp, rho_p, u_mf(rho_p, a.dp, u_g), d_p0, rho_p0, n_p))

    todo = [] if a.reportOnly else [r for r, *_ in runs.values()
                                    if not r.done()]
    for r in todo:
        r.side_by_side = a.jobs
    print('circulationStudy: %d runs, %d done, %d to run, %d side by side; '
          'raw runs in %s' % (len(runs), sum(r.done() for r, *_ in
                                             runs.values()), len(todo),
                              a.jobs, a.runs), flush=True)
    interrupted = sweep.run_all(todo, a.jobs, a.hours)

    rows, results = [], {}
    for cause, (r, n_p, d_p, rho_p, e, mu) in runs.items():
        if not r.done():
            continue
        res = sweep.add_bubbles(r)
        results[cause] = res
        row = dict(cause=cause, grid=a.grid, n_p=n_p, d_p=d_p, rho_p=rho_p,
                   wall_e=e, wall_mu=mu, outcome=res['outcome'],
                   wall_s_per_sim_s=res.get('wall_per_simulated_s'),
                   bubble_diameter_median=res.get('bubble_diameter_median'))
        if res['outcome'] == 'ok' and 'lateral' in res:
            tests = [(L['height'], core_annulus(L['vp'], L['vp_error']))
                     for L in res['lateral']]
            row.update(core_annulus=tests, core_annulus_heights=' '.join(
                '%g' % h for h, t in tests if t['pattern']),
                bed_height=res['bed_height'],
                bed_height_error=res['bed_height_error'],
                pressure_rms=res['pressure_rms'])
        rows.append(row)
    if not rows:
        print('circulationStudy: no completed run yet')
        return 130 if interrupted else 0
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, 'summary.csv'), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=SUMMARY, extrasaction='ignore')
        w.writeheader()
        w.writerows(rows)
    plot(results, a, os.path.join(out, 'circulation.png'))
    missing = [c for c in runs if c not in results]
    with open(os.path.join(out, 'report.md'), 'w') as f:
        f.write('\n'.join(report_lines(a, rows, missing)) + '\n')
    for row in rows:
        print('circulationStudy: %-16s %s: core-annulus at %s' % (
            row['cause'], row['outcome'],
            row.get('core_annulus_heights') or 'no height'))
    return 130 if interrupted else 0


def plot(results, a, path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, len(a.heights), figsize=(5.5*len(a.heights),
                                                       4.2), squeeze=False)
    for cause, res in results.items():
        if res['outcome'] != 'ok' or 'lateral' not in res:
            continue
        x = np.asarray(res['x'])
        for j, L in enumerate(res['lateral'][:len(a.heights)]):
            ax[0][j].errorbar(x, L['vp'], yerr=2*np.asarray(L['vp_error']),
                              capsize=2, label=cause)
            ax[0][j].set_title('lateral v_p at h = %g m (bars: 2 block '
                               'errors)' % L['height'], fontsize=9)
    for x in ax[0]:
        x.axhline(0, color='grey', lw=0.5)
        x.set_xlabel('x (m)')
        x.set_ylabel('v_p (m/s)')
        x.legend(fontsize=8)
    fig.suptitle('bed %s, %s, %s, n_p %d, %g s (averages from %g s)'
                 % (a.bed, a.grid, a.model, a.np, a.time, a.statsFrom))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def report_lines(a, rows, missing):
    def f(x, fmt):
        return '' if x is None else fmt % x
    lines = ['# Why no core-annulus circulation: candidate causes', '',
             'Written by `validation/circulationStudy` on %s: bed %s, grid '
             '%s, %s, n_p %d (the baseline\'s), H_d = 1, %g s from the packed '
             'bed with averages over %g-%g s (5 time blocks), snapshots every '
             '%g s, the adaptive step, one rank per run. The baseline is the '
             'grid study\'s run of this grid.'
             % (datetime.date.today().isoformat(), a.bed, a.grid, a.model,
                a.np, a.time, a.statsFrom, a.time, a.sample), '']
    if missing:
        lines += ['Not yet run (the same command continues): %s.'
                  % ', '.join(missing), '']
    lines += ['| run | n_p | d_p (m) | rho_p (kg/m3) | wall e, mu | outcome | '
              'bed height (m) | inlet pressure rms (Pa) | median bubble (m) | '
              'core-annulus: core v_p, walls v_p (m/s) | wall s per sim s |',
              '|---|---|---|---|---|---|---|---|---|---|---|']
    for r in rows:
        ca = '; '.join('%g m: %+.4f +- %.4f, %+.4f +- %.4f%s' % (
            h, t['core_vp'], t['core_vp_error'], t['wall_vp'],
            t['wall_vp_error'], ' (pattern)' if t['pattern'] else '')
            for h, t in r.get('core_annulus', []))
        lines.append('| %s | %d | %g | %.4g | %g, %g | %s | %s | %s | %s | %s '
                     '| %s |' % (r['cause'], r['n_p'], r['d_p'], r['rho_p'],
                                 r['wall_e'], r['wall_mu'], r['outcome'],
                                 f(r.get('bed_height'), '%.3f'),
                                 f(r.get('pressure_rms'), '%.0f'),
                                 f(r.get('bubble_diameter_median'), '%.3f'),
                                 ca, f(r.get('wall_s_per_sim_s'), '%.0f')))
    lines += ['', 'The core-annulus test: v_p over the central half and over '
              'the quarter next to each wall, with block errors; the pattern '
              'is there when the core rises and the walls fall, each beyond '
              'twice its error. `circulation.png`: the lateral v_p of each '
              'run.', '']
    return lines
