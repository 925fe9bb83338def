# -----------------------------------------------------------------------------
# scaledmppic.studies.fullgrid: what validation/fullGrid does (its header lists the
# options and what it writes).
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import csv
import datetime
import json
import os
import re
import shutil
import subprocess
import sys
import numpy as np
from .. import foamcase as fc
from .. import runmeasures
from . import sweep
from ..runmeasures import core_annulus
from ..bedstats import AxialProfiles
from ..foamio import (case_setting,
                                read_verdict, time_dirs)
from ..commands import UsageError
from .. import ROOT

HERE = os.path.join(ROOT, 'validation')

# bubblingCheck pairs bubbles of consecutive snapshots within 3 cells (plus
# their radius): too far apart for bubbles rising at about 0.25 m/s (bed 1
# quick: 0.27 m/s, paper's grid: 0.20 m/s) when they move more than that
RISE_SCALE, PAIRING_CELLS = 0.25, 3


def make_and_run(a, case):
    """Make the case from the tutorial (unless it exists) and run it, or
    continue it from its last written time."""
    if not os.path.isdir(case):
        shutil.copytree(sweep.tutorial_dir(a.bed), case)
        settings = os.path.join(case, 'system', 'caseSettings')
        for key, value in (('statsStart', a.statsStart),
                           ('writeInterval', a.writeInterval)):
            subprocess.run(['foamDictionary', '-entry', 'full/' + key, '-set',
                            str(value), settings], check=True,
                           stdout=subprocess.DEVNULL)
        # binary snapshots; edited as text: foamDictionary -set would write
        # the controlDict back with caseSettings expanded into it, so that
        # the variant's values that Allrun sets there would not reach it
        control = os.path.join(case, 'system', 'controlDict')
        text = open(control).read()
        with open(control, 'w') as f:
            f.write(re.sub(r'^(writeFormat\s+)\w+;', r'\1binary;', text,
                           flags=re.M))
        cmd = ['./Allrun', '-full', '-np', str(a.np), '-model', a.model,
               '-ranks', str(a.ranks), '-endTime', str(a.endTime), '-noPlots']
        log = 'log.Allrun'
    else:
        # continued: the solver restarts from the latest complete time
        cmd = (['mpirun', '-np', str(a.ranks), sweep.SOLVER, '-parallel']
               if a.ranks > 1 else [sweep.SOLVER])
        log = 'log.' + sweep.SOLVER + '.continued'
    print('fullGrid: %s in %s (log: %s)' % (' '.join(cmd), case, log),
          flush=True)
    # the output to the log and here (Allrun's progress line per percent)
    with open(os.path.join(case, log), 'a') as f:
        p = subprocess.Popen(cmd, cwd=case, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True)
        for line in p.stdout:
            f.write(line)
            if log == 'log.Allrun' or 'FOAM FATAL' in line:
                print(line, end='', flush=True)
        rc = p.wait()
    if a.ranks > 1 and log != 'log.Allrun':
        subprocess.run(['reconstructPar', '-newTimes'], cwd=case, check=True,
                       stdout=subprocess.DEVNULL)
    return rc


def cost(case):
    """Solver wall time, steps and the mean step (bedMonitor's tables)."""
    c = sweep.solver_cost(case)
    end, steps = c['last_time'], c['steps']
    return dict(wall_s=c['wall_s'], steps=steps, simulated_s=end,
                mean_deltaT=end/steps if steps else None,
                wall_per_simulated_s=c['wall_s']/end if end else None,
                parcels=c['parcels'])


def plot(res, path):
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    lat = res['lateral']
    fig, ax = plt.subplots(1, 3, figsize=(13, 4))
    ax[0].plot(res['axial'], res['z'], 'k-')
    ax[0].set_xlabel('eps_s (width average)')
    ax[0].set_ylabel('z (m)')
    ax[0].set_title('axial, %g-%g s' % (res['stats_from'], res['end_time']))
    x = np.asarray(res['x'])
    for j, (key, label) in enumerate((('eps', 'eps_s'), ('vp', 'v_p (m/s)'))):
        a = ax[1 + j]
        for L in lat:
            a.errorbar(x, L[key], yerr=2*np.asarray(L[key + '_error']),
                       capsize=2, label='h = %g m' % L['height'])
        if key == 'vp':
            a.axhline(0, color='grey', lw=0.5)
        a.set_xlabel('x (m)')
        a.set_ylabel(label)
        a.set_title('lateral %s (bars: 2 block errors)' % label)
        a.legend(fontsize=8)
    fig.suptitle('bed %s, %s grid, %s, n_p %d, %g s' % (
        res['bed'], res['grid'], res['model'], res['n_p'], res['end_time']))
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def report_lines(res):
    c = res['cost']
    b = res.get('bubbling', {})
    lines = ['# Bed %s on the paper\'s grid' % res['bed'], '',
             'Written by `validation/fullGrid` on %s from one run: %s, n_p %d '
             '(%d parcels), grid %s, %d rank(s), %g s, averages over %g-%g s '
             '(5 time blocks), snapshots every %g s. Outcome: %s.'
             % (datetime.date.today().isoformat(), res['model'], res['n_p'],
                c['parcels'], res['grid'], res['ranks'], res['end_time'],
                res['stats_from'], res['end_time'], res['write_interval'],
                res['outcome']), '',
             '## Cost', '',
             'Solver wall time %.0f s for %g simulated s (%.0f wall s per '
             'simulated s, %d ranks), %d steps, mean step %.3g s.'
             % (c['wall_s'], c['simulated_s'], c['wall_per_simulated_s'] or 0,
                res['ranks'], c['steps'], c['mean_deltaT'] or 0), '',
             '## Core-annulus test', '',
             'v_p averaged over the central half of the width (core) and over '
             'the quarter next to each wall, with the standard error of the '
             'window\'s mean from 5 time blocks; the pattern is there when the '
             'core rises and the walls fall, each beyond twice its error.', '',
             '| height (m) | core v_p (m/s) | error | walls v_p (m/s) | error '
             '| core up | walls down |', '|---|---|---|---|---|---|---|']
    for L in res['lateral']:
        t = L['core_annulus']
        lines.append('| %g | %.4f | %.4f | %.4f | %.4f | %s | %s |'
                     % (L['height'], t['core_vp'], t['core_vp_error'],
                        t['wall_vp'], t['wall_vp_error'],
                        'yes' if t['core_up'] else 'no',
                        'yes' if t['walls_down'] else 'no'))
    lines += ['', '## The bed', '',
              'Mean bed height %.3f m (static %.3f m); inlet pressure rms %.1f '
              'Pa, dominant frequency %.2f Hz (block error %.2f Hz); largest '
              'time-averaged cell eps_s %.3f, %.1f%% of the bed cell-time above '
              'alphaPacked %.2f.'
              % (res['bed_height'], res.get('static_bed', float('nan')),
                 res['pressure_rms'], res['pressure_frequency'],
                 res['pressure_frequency_error'], res['max_mean_eps_s'],
                 100*res['share_above_packed'], res['alpha_packed'])]
    if b:
        lines += ['', 'Bubbles (`validation/bubblingCheck` over the snapshots '
                  'of the window): bubbling %s; %s' % (
                      'yes' if b.get('bubbling') else 'no',
                      ', '.join('%s %s' % (k, ('%.3g' % v) if isinstance(
                          v, float) else v) for k, v in b.items()
                          if k in ('bubbles_per_snapshot', 'snapshot_pairs',
                                   'pairs_with_rising_bubble',
                                   'bubble_diameter_median',
                                   'bubble_diameter_max',
                                   'rise_velocity_median',
                                   'rising_share_central_half'))) + '.']
    dt = b.get('snapshot_interval_s')
    cell = res.get('cell_height')
    if dt and cell and RISE_SCALE*dt > PAIRING_CELLS*cell:
        lines += ['', 'The snapshots are %g s apart: a bubble rising at %g m/s '
                  'moves %.0f cells between two of them, beyond the %d cells '
                  'within which the check pairs bubbles, so that it cannot '
                  'see them rise (rerun a short window with a snapshot every '
                  '%.2g s or less).' % (dt, RISE_SCALE, RISE_SCALE*dt/cell,
                                        PAIRING_CELLS,
                                        PAIRING_CELLS*cell/RISE_SCALE)]
    lines += ['', 'Pictures: `fullgrid.png` (axial profile, lateral eps_s and '
              'v_p with two block errors), `snapshots.png` (eps_s at six '
              'written times), `profiles.png`; tables `axial.csv`, '
              '`lateral.csv`; everything in `result.json`.', '']
    return lines




def run(a):
    """validation/fullGrid: what the command does with its options a."""
    if not 0 <= a.statsStart < a.endTime:
        raise UsageError('-statsStart must lie in [0, -endTime)')
    if a.ranks < 1 or a.np < 1:
        raise UsageError('-ranks and -np need positive whole numbers')
    out = a.out or os.path.join(HERE, 'report', 'fullgrid-bed' + a.bed)
    if a.case:
        case = os.path.abspath(a.case)
        if not os.path.isdir(os.path.join(case, 'postProcessing')):
            sys.exit('fullGrid: -case %s: no postProcessing folder (not a '
                     'run)' % case)
    else:
        case = os.path.join(a.runs, 'fullgrid-bed%s-np%d-%s%s'
                            % (a.bed, a.np, a.model,
                               fc.mesh_tag(fc.mesh_blocks(
                                   sweep.tutorial_dir(a.bed)))))
        make_and_run(a, case)
    t0, t1 = case_setting(case, 'statsStart'), case_setting(case, 'endTime')
    verdict = read_verdict(case) or {}
    last = max((float(t) for t in time_dirs(case)), default=0.0)
    if verdict.get('outcome') != 'ok' or abs(last - t1) > 1e-9:
        sys.exit('fullGrid: the run in %s did not reach its end time %g s '
                 '(latest time %g s, guard: %s %s); the same command continues '
                 'it' % (case, t1, last, verdict.get('outcome', 'no verdict'),
                         verdict.get('message', '')))

    prof = AxialProfiles(case)
    res = dict(bed=a.bed, model=cloud_entry(case, 'scalingModel'),
               n_p=int(round(float(cloud_entry(case, 'nParticle')))),
               grid='%dx%d' % (int(case_setting(case, 'nx')),
                               int(case_setting(case, 'ny'))),
               ranks=a.ranks, end_time=t1, stats_from=t0,
               write_interval=case_setting(case, 'writeInterval'),
               outcome=verdict.get('outcome'), z=prof.z.tolist(),
               cell_height=case_setting(case, 'height')/int(case_setting(
                   case, 'ny')))
    res.update(runmeasures.measure(case, t0, t1, a.heights))
    res['axial'] = np.mean(res['axial_blocks'], axis=0).tolist()
    res['cost'] = cost(case)
    if np.any(np.diff(res['x']) <= 0):
        sys.exit('fullGrid: %s: the columns are not in order across the '
                 'width' % case)
    for L in res['lateral']:
        L['core_annulus'] = core_annulus(L['vp'], L['vp_error'])
    os.makedirs(out, exist_ok=True)
    bub = os.path.join(out, 'bubbling.json')
    subprocess.run([os.path.join(HERE, 'bubblingCheck'), '-case', case,
                    '-json', bub], stdout=subprocess.DEVNULL)
    if os.path.exists(bub):
        res['bubbling'] = {k: v for k, v in json.load(open(bub)).items()
                           if not isinstance(v, list)}
        res['static_bed'] = res['bubbling'].get('static_bed_m')
    subprocess.run([os.path.join(ROOT, 'bin', 'bedProfiles'), '-case', case],
                   check=True, stdout=subprocess.DEVNULL)
    for f in ('snapshots.png', 'profiles.png'):
        shutil.copy(os.path.join(case, 'profiles', f), os.path.join(out, f))

    with open(os.path.join(out, 'result.json'), 'w') as f:
        json.dump(res, f, indent=1)
    with open(os.path.join(out, 'axial.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(['z_m', 'eps_s', 'block_error'])
        w.writerows(zip(res['z'], res['axial'], res['axial_block_error']))
    with open(os.path.join(out, 'lateral.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(['height_m', 'x_m', 'eps_s', 'eps_s_error', 'v_p',
                    'v_p_error'])
        for L in res['lateral']:
            for row in zip(res['x'], L['eps'], L['eps_error'], L['vp'],
                           L['vp_error']):
                w.writerow([L['height']] + list(row))
    plot(res, os.path.join(out, 'fullgrid.png'))
    with open(os.path.join(out, 'report.md'), 'w') as f:
        f.write('\n'.join(report_lines(res)) + '\n')
    for L in res['lateral']:
        t = L['core_annulus']
        print('fullGrid: h %g m: core v_p %.4f +- %.4f, walls %.4f +- %.4f: '
              'core-annulus pattern %s' % (L['height'], t['core_vp'],
                                           t['core_vp_error'], t['wall_vp'],
                                           t['wall_vp_error'],
                                           'yes' if t['pattern'] else 'no'))
    print('fullGrid: report in %s' % out)
    return 0


def cloud_entry(case, key):
    """The value of the first 'key value;' in constant/cloudProperties (as
    text; scalingModel and the initial bed's nParticle appear once)."""
    path = os.path.join(case, 'constant', 'cloudProperties')
    m = re.search(r'^\s*' + key + r'\s+([^\s;]+)\s*;', open(path).read(),
                  re.M)
    if not m:
        sys.exit('fullGrid: %s missing in %s' % (key, path))
    return m.group(1)
