# -----------------------------------------------------------------------------
# scaledmppic.studies.reference: the reference study's errors and report
# (validation/Allrun -bed reference) - every run of either method against
# the one answer both share, n_p = 1 (k = 1: the factor 1/k^m is 1 and the
# classic and the scaled method are the same model).
#
# The reference is the mean over the n_p = 1 seeds. The error of a run is
#   axial:   rms over the bed rows (the reference's eps_s above 0.02) of
#            eps_s(z) - eps_s,ref(z);
#   lateral: rms across the width of eps_s and of v_p, averaged over the
#            profile heights;
#   height:  |H - H_ref| of the mean bed height;
#   bubbling: |f - f_ref| of the inlet pressure's dominant frequency and
#            |rms - rms_ref| of its fluctuation.
# A (method, n_p) with several seeds gives the mean error, its seed-to-seed
# standard deviation (the spread) and a 90% interval of the mean (Student's
# t). The reference seeds themselves give the floor: each seed against the
# mean of the others; a method without bias and with the reference's noise
# scores about that.
# Needs numpy and matplotlib (Debian's python3).
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import csv
import datetime
import json
import math
import os

import numpy as np

from .sweep import method_deviation, simulated, machine_share, scaling_model
from ..bedstats import rms
from ..seedstats import BED_EPS, spread, noise_check

NAMES = {'none': 'classic (none)', 'similarity': 'scaled (similarity)',
         'power': 'power', 'reference': 'reference (n_p 1)'}
COLOURS = {'none': 'tab:red', 'similarity': 'tab:blue', 'power': 'tab:green',
           'reference': 'black'}
# time-averaged eps_s beyond alphaPacked + this: over-packed (the packing
# limit the scaled packing must hold at every k)
PACKED_MARGIN = 0.02
# the cost the equal-error comparisons and the speed-accuracy chart use:
# CPU s per simulated s (the solver's processes, bash's times); wall time is
# inflated unevenly when runs share the cores
COST = 'cpu_s_per_sim_s'
# the long form (summary.csv): one row per method, n_p and metric; each
# metric's error key, and the key of its skill (or correlation) if any
METRICS = dict(axial_eps_s='skill_axial', lateral_eps_s='skill_lateral_eps',
               lateral_vp='skill_lateral_vp', bed_height=None,
               pressure_rms=None, pressure_frequency=None,
               bubble_diameter=None, rise_velocity=None,
               bubbles_per_second=None)
ERROR_KEY = dict(axial_eps_s='error_axial', lateral_eps_s='error_lateral_eps',
                 lateral_vp='error_lateral_vp', bed_height='error_height',
                 pressure_rms='error_pressure_rms',
                 pressure_frequency='error_pressure_frequency',
                 bubble_diameter='error_bubble_diameter',
                 rise_velocity='error_rise_velocity',
                 bubbles_per_second='error_bubbles_per_second')
# the tracked bubbles' figures (a run's result 'bubbles', from
# validation/bubblingCheck's tracking over the window): a metric has no
# error where n_p 1 or the run has no figure (no bubble found)
BUBBLE_KEY = dict(bubble_diameter='bubble_diameter_median',
                  rise_velocity='rise_velocity_median',
                  bubbles_per_second='rising_bubbles_per_s')
CORRELATION_KEY = dict(lateral_eps_s='corr_lateral_eps',
                       lateral_vp='corr_lateral_vp')
LONG = ['method', 'exponent', 'n_p', 'k', 'seeds', 'step', 'deltaT_mean',
        'metric',
        'error', 'error_90', 'skill', 'correlation', 'cpu_s_per_sim_s',
        'outcome']


def exponent_of(method):
    """The exponent m of a method's 1/k^m ('' for the reference and for
    the power model at the case's own exponent)."""
    if method == 'reference':
        return ''
    m = scaling_model(method)[1]
    if m is None:
        return ''
    return int(m) if m == int(m) else m


def name_of(method):
    return NAMES.get(method, method.replace('-m', ' m '))


def colour_of(method):
    if method in COLOURS:
        return COLOURS[method]
    import matplotlib.cm
    return matplotlib.cm.viridis(min(float(exponent_of(method) or 1)/2, 1.0))
# the wide table (summary-wide.csv)
SUMMARY = ['method', 'n_p', 'k', 'seeds', 'error_axial', 'error_axial_spread',
           'error_axial_90', 'error_lateral_eps', 'error_lateral_vp',
           'error_height', 'error_pressure_frequency', 'error_pressure_rms',
           'wall_s_per_sim_s', 'cpu_s_per_sim_s', 'deltaT', 'max_mean_eps_s',
           'share_above_packed', 'eq44_self', 'outcome']




class Reference:
    """The mean of the n_p = 1 runs' figures."""

    def __init__(self, runs):
        if not runs:
            raise ValueError('no completed n_p = 1 run: nothing to measure '
                             'the others against')
        self.runs = runs
        self.axial = np.mean([r['axial'] for r in runs], axis=0)
        self.mask = self.axial > BED_EPS
        self.lateral = [dict(eps=np.mean([r['lateral'][i]['eps']
                                          for r in runs], axis=0),
                             vp=np.mean([r['lateral'][i]['vp']
                                         for r in runs], axis=0))
                        for i in range(len(runs[0]['lateral']))]
        self.height = float(np.mean([r['bed_height'] for r in runs]))
        # the trivial answers a skill is measured against: the bed at its
        # mean eps_s (axial and lateral), no solids motion (lateral v_p)
        bed = self.axial[self.mask]
        self.trivial_axial = rms(bed - bed.mean())
        self.trivial_lateral_eps = [rms(L['eps'] - L['eps'].mean())
                                    for L in self.lateral]
        self.trivial_lateral_vp = [rms(L['vp']) for L in self.lateral]
        self.freq = float(np.mean([r['pressure_frequency'] for r in runs]))
        self.prms = float(np.mean([r['pressure_rms'] for r in runs]))
        # a bubble figure of n_p 1 only where every seed has it
        self.bubbles = {}
        for metric, key in BUBBLE_KEY.items():
            values = [(r.get('bubbles') or {}).get(key) for r in runs]
            self.bubbles[metric] = (float(np.mean(values)) if all(
                v is not None for v in values) else None)

    def without(self, run):
        """The reference of the other seeds (for a seed's own error)."""
        others = [r for r in self.runs if r is not run]
        return Reference(others) if others else None


def skill(error, trivial):
    """1 - error/trivial: 1 for the reference's answer, 0 for the trivial
    one, below 0 for worse than it; None when the trivial error is 0."""
    return 1 - error/trivial if trivial > 0 else None


def correlation(a, b):
    """Pearson's correlation of two profiles (None if one is flat)."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    sa, sb = a.std(), b.std()
    if sa == 0 or sb == 0:
        return None
    return float(np.mean((a - a.mean())*(b - b.mean()))/(sa*sb))


def _mean(values):
    values = [v for v in values if v is not None]
    return float(np.mean(values)) if values else None


def errors(run, ref):
    """A run's errors against a reference, their skills against the
    trivial answers, and the lateral profiles' correlations with the
    reference's, averaged over the heights (dict)."""
    e_axial = rms((np.asarray(run['axial']) - ref.axial)[ref.mask])
    lat = run['lateral']
    n = range(len(lat))
    e_eps = [rms(np.asarray(lat[i]['eps']) - ref.lateral[i]['eps']) for i in n]
    e_vp = [rms(np.asarray(lat[i]['vp']) - ref.lateral[i]['vp']) for i in n]
    found = run.get('bubbles') or {}
    bubble_errors = {
        ERROR_KEY[m]: (abs(found[key] - ref.bubbles[m])
                       if found.get(key) is not None
                       and ref.bubbles[m] is not None else None)
        for m, key in BUBBLE_KEY.items()}
    return dict(
        **bubble_errors,
        error_axial=e_axial,
        error_lateral_eps=float(np.mean(e_eps)),
        error_lateral_vp=float(np.mean(e_vp)),
        error_height=abs(run['bed_height'] - ref.height),
        error_pressure_frequency=abs(run['pressure_frequency'] - ref.freq),
        error_pressure_rms=abs(run['pressure_rms'] - ref.prms),
        skill_axial=skill(e_axial, ref.trivial_axial),
        skill_lateral_eps=_mean([skill(e, t) for e, t in
                                 zip(e_eps, ref.trivial_lateral_eps)]),
        skill_lateral_vp=_mean([skill(e, t) for e, t in
                                zip(e_vp, ref.trivial_lateral_vp)]),
        corr_lateral_eps=_mean([correlation(lat[i]['eps'],
                                            ref.lateral[i]['eps'])
                                for i in n]),
        corr_lateral_vp=_mean([correlation(lat[i]['vp'],
                                           ref.lateral[i]['vp'])
                               for i in n]))


def mean_step(r):
    """The run's mean time step (its steps over the simulated time)."""
    return simulated(r)/r['steps'] if r.get('steps') else None


def summarize(results):
    """One row per (method, n_p): the reference seeds as method
    'reference', the other runs per scaling model. Returns (rows, the
    Reference)."""
    refs = [r for r in results if r['n_p'] == 1 and r['outcome'] == 'ok'
            and 'axial_blocks' in r]
    ref = Reference(refs)
    groups = {}
    for r in results:
        key = ('reference', 1) if r['n_p'] == 1 else (r['model'], r['n_p'])
        groups.setdefault(key, []).append(r)
    rows = []
    for (method, n_p), runs in sorted(groups.items(),
                                      key=lambda kv: (kv[0][1], kv[0][0])):
        ok = [r for r in runs if r['outcome'] == 'ok' and 'axial_blocks' in r]
        row = dict(method=method, n_p=n_p, k=round(n_p**(1/3), 3),
                   seeds=len(ok), outcome=outcome(runs), step=step_of(runs))
        errs = []
        for r in ok:
            against = ref.without(r) if method == 'reference' else ref
            if against is not None:
                errs.append(errors(r, against))
        for key in ('error_axial', 'error_lateral_eps', 'error_lateral_vp',
                    'error_height', 'error_pressure_frequency',
                    'error_pressure_rms') + tuple(
                        ERROR_KEY[m] for m in BUBBLE_KEY) + tuple(
                        k for k in METRICS.values() if k) + tuple(
                        CORRELATION_KEY.values()):
            values = [e[key] for e in errs if e.get(key) is not None]
            if values:
                m, s, i90 = spread(values)
                row[key] = m
                if key == 'error_axial':
                    row['error_axial_spread'], row['error_axial_90'] = s, i90
                else:
                    row[key + '_spread'], row[key + '_90'] = s, i90
        rows.append(row)
        if ok:
            row['wall_s_per_sim_s'] = float(np.mean(
                [r['wall_per_simulated_s'] for r in ok]))
            # CPU seconds (the solver's processes, as bash's times reports
            # them): less disturbed than wall time when runs share the cores
            row['cpu_s_per_sim_s'] = float(np.mean(
                [r['cpu_s']/simulated(r) for r in ok]))
            row['deltaT'] = float(np.mean([mean_step(r) for r in ok]))
            row['max_mean_eps_s'] = max(r['max_mean_eps_s'] for r in ok)
            row['max_snapshot_eps_s'] = max(r['max_snapshot_eps_s'] for r in ok)
            row['share_above_packed'] = float(np.mean(
                [r['share_above_packed'] for r in ok]))
            row['net_flux_ratio'] = float(np.mean(
                [r['net_flux_rms']/max(r['net_flux_error_rms'], 1e-300)
                 for r in ok]))
            row.update(noise_check(ok))
            # runs that reached their end but packed beyond the limit
            limit = max(r.get('alpha_packed', 0.6) for r in ok) + PACKED_MARGIN
            if row['outcome'] == 'ok' and row['max_mean_eps_s'] > limit:
                row['outcome'] = ('over-packed: time-averaged eps_s up to '
                                  '%.3f, %.0f%% of the bed cell-time above '
                                  'alphaPacked' % (
                                      row['max_mean_eps_s'],
                                      100*row['share_above_packed']))
    # the paper's Eq. 44 as the earlier sweeps used it: each method's runs
    # (first seed) against its own smallest n_p above 1
    for m in set(r['method'] for r in rows) - {'reference'}:
        first = [r for r in results if r['model'] == m and r['n_p'] > 1
                 and r.get('seed') in (None, min_seed(results))]
        dev = method_deviation(first)
        if dev:
            for row in rows:
                if row['method'] == m:
                    row['eq44_self'] = dev['axial']['per_run'].get(row['n_p'])
                    row['eq44_reference_n_p'] = dev['reference_n_p']
    return rows, ref


def long_rows(rows):
    """The summary in long form: one row per method, n_p and metric, with
    the error against n_p 1, its 90% interval, the skill against the
    trivial answer and, for a lateral profile, its correlation with
    n_p 1's."""
    out = []
    for r in rows:
        for metric, skill_key in METRICS.items():
            key = ERROR_KEY[metric]
            if r.get(key) is None:
                continue
            out.append(dict(
                method=r['method'], exponent=exponent_of(r['method']),
                n_p=r['n_p'], k=r['k'], seeds=r['seeds'], step=r.get('step'),
                deltaT_mean=r.get('deltaT'), metric=metric, error=r[key],
                error_90=r.get(key + '_90'),
                skill=r.get(skill_key) if skill_key else None,
                correlation=r.get(CORRELATION_KEY.get(metric, '')),
                cpu_s_per_sim_s=r.get('cpu_s_per_sim_s'),
                outcome=r['outcome']))
    return out


def closer_of(classic, scaled):
    """Which of two (error, 90% half-width) is closer to n_p 1: 'tie' when
    the intervals overlap, 'no interval' when either has none (one seed)."""
    (ec, ic), (es, is_) = classic, scaled
    if ic is None or is_ is None:
        return 'no interval'
    if abs(ec - es) <= ic + is_:
        return 'tie'
    return 'classic' if ec < es else 'scaled'


def closer_table(long):
    """Per n_p and metric, the classic and the scaled method's errors and
    which is closer (closer_of)."""
    by = {(r['n_p'], r['metric'], r['method']): r for r in long}
    out = []
    for n_p in sorted({r['n_p'] for r in long}):
        for metric in METRICS:
            c, s = (by.get((n_p, metric, m)) for m in ('none', 'similarity'))
            if c is None or s is None:
                continue
            out.append(dict(n_p=n_p, metric=metric, classic=c['error'],
                            classic_90=c['error_90'], scaled=s['error'],
                            scaled_90=s['error_90'],
                            closer=closer_of((c['error'], c['error_90']),
                                             (s['error'], s['error_90']))))
    return out


def write_table(path, columns, rows):
    with open(path, 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows:
            w.writerow(['' if r.get(k) is None else
                        ('%.6g' % r[k] if isinstance(r[k], float) else r[k])
                        for k in columns])


def step_of(runs):
    """'adaptive', or 'fixed <dt>' when the runs ran at one fixed step."""
    steps = {r.get('delta_t') for r in runs}
    if steps == {None}:
        return 'adaptive'
    return '; '.join('adaptive' if s is None else 'fixed %g' % s
                     for s in sorted(steps, key=lambda s: s or 0))


TIMESTEP = ['method', 'n_p', 'step', 'deltaT', 'seeds', 'metric', 'error',
            'error_90', COST, 'outcome', 'source']


def summaries(folders):
    """(the folder's name, a row) for every row but n_p 1's of the long
    summary.csv of each folder, in order."""
    for folder in folders:
        with open(os.path.join(folder, 'summary.csv')) as f:
            for r in csv.DictReader(f):
                if r['method'] != 'reference':
                    yield os.path.basename(os.path.normpath(folder)), r


def step_rows(out, folders=()):
    """The rows of timestep.csv: the errors against n_p 1 of the methods'
    runs (n_p > 1) in the long summaries of out and of folders (the same
    study run at other steps, each against the same n_p 1 runs), side by
    side by method, n_p and step (a result copied into several folders
    once)."""
    rows, seen = [], set()
    for source, r in summaries([out] + list(folders)):
        if 'step' not in r:
            continue
        # a folder may hold a copy of another's runs (the adaptive ones it
        # is compared with): each result once, where first found
        same = (r['method'], r['n_p'], r['step'], r['metric'], r['error'])
        if same in seen:
            continue
        seen.add(same)
        rows.append(dict(method=r['method'], n_p=int(r['n_p']),
                         step=r['step'], deltaT=r['deltaT_mean'],
                         seeds=r['seeds'], metric=r['metric'],
                         error=r['error'], error_90=r['error_90'],
                         **{COST: r[COST]}, outcome=r['outcome'],
                         source=source))
    rows.sort(key=lambda r: (r['n_p'], r['metric'], r['method'],
                             r['step'] != 'adaptive', r['deltaT']))
    return rows


def kept_results(folder):
    """The kept result.json of every run in folder/runs/<grid>/<run>."""
    top, found = os.path.join(folder, 'runs'), []
    for grid in sorted(os.listdir(top)) if os.path.isdir(top) else []:
        for name in sorted(os.listdir(os.path.join(top, grid))):
            path = os.path.join(top, grid, name, 'result.json')
            if os.path.exists(path):
                with open(path) as f:
                    found.append(json.load(f))
    return found


def np1_runs(folder):
    """The completed, measured n_p 1 runs kept in folder."""
    return [r for r in kept_results(folder) if r['n_p'] == 1
            and r['outcome'] == 'ok' and 'axial_blocks' in r]


def same_run(a, b):
    """a and b are one run (a kept result copied into another folder)."""
    return all(a.get(k) == b.get(k) for k in
               ('seed', 'delta_t', 'parcels', 'steps', 'cpu_s'))


def reference_rows(out, folders, chosen):
    """The n_p 1 answer against itself. First the adaptive n_p 1 seeds'
    own spread (each seed against the mean of the others, as out's summary
    has it), then the n_p 1 runs of folders for which chosen(run) holds
    (the bed at another step, or another depth), grouped by step and parcel
    count, against the mean of out's adaptive n_p 1 runs (one seed: no
    interval); in a folder whose n_p 1 runs are all at one fixed step (a
    report measured against the n_p 1 at half its step), against those.
    A copy of one of out's own runs is skipped. The answer does not move
    with what those runs change when their errors lie within the seeds'
    own spread."""
    own = np1_runs(out)
    # what out's own report is measured against
    measured_against = [r for r in own if r.get('delta_t') is None]
    if not measured_against and len({r.get('delta_t') for r in own}) == 1:
        measured_against = own
    parcels = measured_against[0].get('parcels') if measured_against else None
    rows = []
    with open(os.path.join(out, 'summary.csv')) as f:
        for r in csv.DictReader(f):
            if r['method'] == 'reference' and r.get('step') == 'adaptive':
                rows.append(dict(method='reference', n_p=1, step='adaptive',
                                 deltaT=r['deltaT_mean'], parcels=parcels,
                                 seeds=r['seeds'], metric=r['metric'],
                                 error=r['error'], error_90=r['error_90'],
                                 **{COST: r[COST]}, outcome=r['outcome'],
                                 source=os.path.basename(
                                     os.path.normpath(out))))
    if not measured_against:
        return rows
    ref = Reference(measured_against)
    for folder in folders:
        groups = {}
        for r in np1_runs(folder):
            if chosen(r) and not any(same_run(r, a) for a in measured_against):
                groups.setdefault((r.get('delta_t') or 0, r.get('parcels')),
                                  []).append(r)
        for (dt, n), runs in sorted(groups.items()):
            errs = [errors(r, ref) for r in runs]
            for metric in METRICS:
                values = [e[ERROR_KEY[metric]] for e in errs
                          if e.get(ERROR_KEY[metric]) is not None]
                if not values:
                    continue
                m, _, i90 = spread(values)
                rows.append(dict(
                    method='reference', n_p=1,
                    step='fixed %g' % dt if dt else 'adaptive',
                    deltaT=float(np.mean([mean_step(r) for r in runs])),
                    parcels=n, seeds=len(runs), metric=metric, error=m,
                    error_90=i90,
                    **{COST: float(np.mean([r['cpu_s']/simulated(r)
                                            for r in runs]))},
                    outcome='ok',
                    source=os.path.basename(os.path.normpath(folder))))
    return rows


def reference_step_rows(out, folders):
    """timestep.csv's n_p 1 rows: is the reference converged in its step?
    reference_rows with the n_p 1 runs of folders at a fixed step. The
    reference is converged in its step when their errors lie within the
    seeds' own spread."""
    return reference_rows(out, folders, lambda r: r.get('delta_t') is not None)


NP1 = ['step', 'deltaT', 'parcels', 'seeds', 'metric', 'error', 'error_90',
       COST, 'source']


def write_np1(out, folders):
    """np1.csv in out: reference_rows with every n_p 1 run of folders (at
    any step, on any bed of the same grid, e.g. the bed at twice its
    depth), by metric, the seeds' own spread first."""
    rows = sorted(reference_rows(out, folders, lambda r: True),
                  key=lambda r: (r['metric'], r['source'] != os.path.basename(
                      os.path.normpath(out)), r['source']))
    write_table(os.path.join(out, 'np1.csv'), NP1, rows)
    return rows


def write_timestep(out, folders):
    """timestep.csv (the n_p 1 rows of reference_step_rows, then
    step_rows) and equal-error.csv in out."""
    rows = step_rows(out, folders)
    write_table(os.path.join(out, 'timestep.csv'), TIMESTEP,
                sorted(reference_step_rows(out, folders),
                       key=lambda r: (r['metric'], r['step'] != 'adaptive'))
                + rows)
    write_equal_error(out, rows)
    return rows


EQUAL_ERROR = ['classic_step', 'n_p', 'error_axial', COST, 'classic_n_p',
               'classic_' + COST, 'n_p_ratio', 'cpu_ratio']
# a fixed step this close to the scaled method's mean adaptive step at the
# same n_p is "the scaled method's step"
SAME_STEP = 0.05


def equal_error_rows(rows):
    """From the step table's rows: for each scaled n_p at its adaptive
    step, the classic method's n_p and CPU time per simulated second at the
    same axial error (interpolated as cost_at_equal_error does; completed
    runs only, as there), once along the classic method's adaptive runs and
    once along its runs fixed at the scaled method's mean step; the ratios
    classic/scaled in cost and scaled/classic in n_p."""
    axial = [dict(r, n_p=int(r['n_p']), error_axial=float(r['error']),
                  **{COST: float(r[COST])}) for r in rows
             if r['metric'] == 'axial_eps_s' and r.get(COST) not in (None, '')
             and r['outcome'] == 'ok']
    scaled = sorted((r for r in axial if r['method'] == 'similarity'
                     and r['step'] == 'adaptive'), key=lambda r: r['n_p'])
    step = {r['n_p']: float(r['deltaT']) for r in scaled}

    def at_scaled_step(r):
        return (r['step'].startswith('fixed') and r['n_p'] in step and
                abs(float(r['deltaT'])/step[r['n_p']] - 1) <= SAME_STEP)
    curves = (('adaptive', lambda r: r['step'] == 'adaptive'),
              ("the scaled method's", at_scaled_step))
    out = []
    for name, chosen in curves:
        runs = scaled + [r for r in axial if r['method'] == 'none'
                         and chosen(r)]
        # the same brackets in both: a scaled n_p has both or neither
        for (n_p, e, cost, c_c), (_, _, _, n_c) in zip(
                cost_at_equal_error(runs), cost_at_equal_error(runs, 'n_p')):
            out.append({'classic_step': name, 'n_p': n_p, 'error_axial': e,
                        COST: cost, 'classic_n_p': n_c,
                        'classic_' + COST: c_c, 'n_p_ratio': n_p/n_c,
                        'cpu_ratio': c_c/cost})
    return out


def write_equal_error(out, rows):
    """equal-error.csv in out (equal_error_rows)."""
    table = equal_error_rows(rows)
    write_table(os.path.join(out, 'equal-error.csv'), EQUAL_ERROR, table)
    return table


EXPONENT = ['exponent', 'n_p', 'metric', 'method', 'seeds', 'error',
            'error_90', 'source']


def write_exponent(out, folders):
    """exponent.csv and exponent.png in out: each metric's error against
    n_p 1 as a function of the exponent m of 1/k^m (none is m 0,
    similarity m 1, power:M m M), from the long summaries of out and of
    folders (each against the same n_p 1 runs), at the adaptive step; a
    result copied into several folders once."""
    rows, seen = [], set()
    for source, r in summaries([out] + list(folders)):
        if r['exponent'] == '' or r.get('step', 'adaptive') != 'adaptive':
            continue
        key = (r['exponent'], r['n_p'], r['metric'])
        if key in seen:
            continue
        seen.add(key)
        rows.append(dict(exponent=float(r['exponent']), n_p=int(r['n_p']),
                         metric=r['metric'], method=r['method'],
                         seeds=r['seeds'], error=r['error'],
                         error_90=r['error_90'], source=source))
    rows.sort(key=lambda r: (r['metric'], r['n_p'], r['exponent']))
    write_table(os.path.join(out, 'exponent.csv'), EXPONENT, rows)
    plot_exponent(out, rows)
    return rows


def plot_exponent(out, rows):
    """Every metric's error against m, a line per n_p run at three
    exponents or more (the others are the study's m 0 and 1), bars: 90%."""
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        return
    metrics = sorted({r['metric'] for r in rows})
    if not metrics:
        return
    cols = 3
    fig, axes = plt.subplots((len(metrics) + cols - 1)//cols, cols,
                             figsize=(11, 3*((len(metrics) + cols - 1)//cols)),
                             squeeze=False)
    for ax, metric in zip(axes.flat, metrics):
        for n_p in sorted({r['n_p'] for r in rows if r['metric'] == metric}):
            pts = [r for r in rows if r['metric'] == metric
                   and r['n_p'] == n_p and r['error'] != '']
            if len(pts) < 3:
                continue
            ax.errorbar([r['exponent'] for r in pts],
                        [float(r['error']) for r in pts],
                        yerr=[float(r['error_90'] or 0) for r in pts],
                        marker='o', capsize=3, label='n_p %d' % n_p)
        ax.set_title(metric, fontsize=9)
        ax.set_xlabel('m (the force times 1/k^m)', fontsize=8)
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(metrics):]:
        ax.axis('off')
    fig.suptitle('error against n_p 1 by exponent (0: classic, 1: the '
                 'paper\'s scaling)')
    fig.tight_layout()
    fig.savefig(os.path.join(out, 'exponent.png'), dpi=90)
    plt.close(fig)


def min_seed(results):
    seeds = [r.get('seed') for r in results if r.get('seed') is not None]
    return min(seeds) if seeds else None


def outcome(runs):
    """ok, or what stopped the runs that did not end well."""
    bad = [r for r in runs if r['outcome'] != 'ok']
    if not bad:
        return 'ok'
    return '; '.join('%s%s at %.3g s' % (r['outcome'],
                                         '' if r.get('seed') is None
                                         else ' (seed %s)' % r['seed'],
                                         simulated(r)) for r in bad)


def equal_error_costs(rows, floor):
    """For errors of 1.5, 2 and 3 times the floor: the cheapest completed
    n_p of each method within it, and the cost ratio classic/scaled."""
    out = []
    for factor in (1.5, 2.0, 3.0):
        limit = factor*floor
        best = {}
        for m in ('none', 'similarity'):
            within = [r for r in rows if r['method'] == m and r['outcome'] == 'ok'
                      and r.get('error_axial') is not None
                      and r['error_axial'] <= limit]
            best[m] = min(within, key=lambda r: r[COST],
                          default=None)
        out.append((factor, limit, best['none'], best['similarity']))
    return out


def interpolated_cost(runs, error, key=COST):
    """The CPU time per simulated second (or another positive figure, key)
    at which the runs (one method, sorted by n_p) would reach the axial
    error, interpolated linearly in the error and in log cost between the
    two runs whose errors bracket it; None outside their range."""
    pts = [(r['error_axial'], r[key]) for r in runs]
    for (e0, c0), (e1, c1) in zip(pts, pts[1:]):
        if min(e0, e1) <= error <= max(e0, e1) and e0 != e1:
            w = (error - e0)/(e1 - e0)
            return math.exp(math.log(c0) + w*(math.log(c1) - math.log(c0)))
    return None


def cost_at_equal_error(rows, key=COST):
    """For each scaled n_p: (n_p, its axial error, its cost, the classic
    method's cost interpolated at the same error); with key='n_p', the
    classic n_p interpolated (in log n_p) in place of the costs."""
    def curve(m):
        return sorted((r for r in rows if r['method'] == m
                       and r['outcome'] == 'ok'
                       and r.get('error_axial') is not None),
                      key=lambda r: r['n_p'])
    classic = curve('none')
    out = []
    for r in curve('similarity'):
        c = interpolated_cost(classic, r['error_axial'], key)
        if c:
            out.append((r['n_p'], r['error_axial'], r[key], c))
    return out


def fmt(x, f='%.4f'):
    return '-' if x is None or (isinstance(x, float) and math.isnan(x)) \
        else f % x


def write(results, out, settings):
    """summary.csv, runs.csv, the charts and report.md of the study."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    os.makedirs(out, exist_ok=True)
    rows, ref = summarize(results)
    long = long_rows(rows)
    write_table(os.path.join(out, 'summary.csv'), LONG, long)
    write_table(os.path.join(out, 'closer.csv'),
                ['n_p', 'metric', 'classic', 'classic_90', 'scaled',
                 'scaled_90', 'closer'], closer_table(long))
    with open(os.path.join(out, 'summary-wide.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(SUMMARY)
        for r in rows:
            w.writerow([r.get(k) if not isinstance(r.get(k), float)
                        else '%.6g' % r[k] for k in SUMMARY])
    with open(os.path.join(out, 'runs.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(['model', 'n_p', 'seed', 'parcels', 'outcome', 'fail_time_s',
                    'reason', 'steps', 'mean_deltaT_s', 'solver_wall_s',
                    'wall_per_simulated_s', 'bed_height_m',
                    'pressure_frequency_Hz', 'pressure_rms_Pa',
                    'max_mean_eps_s', 'max_snapshot_eps_s',
                    'share_above_packed', 'net_flux_rms', 'net_flux_error_rms',
                    'side_by_side'])
        for r in sorted(results, key=lambda r: (r['n_p'], r['model'],
                                                r.get('seed') or 0)):
            okr = r['outcome'] == 'ok' and 'axial_blocks' in r
            w.writerow([r['model'], r['n_p'], r.get('seed'), r['parcels'],
                        r['outcome'], r.get('fail_time'), r.get('reason'),
                        r['steps'], fmt(mean_step(r), '%.3e'),
                        round(r['wall_s'], 1),
                        fmt(r.get('wall_per_simulated_s'), '%.2f')]
                       + ([fmt(r[k], f) for k, f in (
                           ('bed_height', '%.4f'),
                           ('pressure_frequency', '%.3f'),
                           ('pressure_rms', '%.2f'),
                           ('max_mean_eps_s', '%.3f'),
                           ('max_snapshot_eps_s', '%.3f'),
                           ('share_above_packed', '%.4f'),
                           ('net_flux_rms', '%.2e'),
                           ('net_flux_error_rms', '%.2e'))]
                          if okr else [''] * 8)
                       + [r.get('side_by_side')])
    plot_chart(plt, rows, os.path.join(out, 'reference-speed-accuracy.png'))
    plot_profiles(plt, results, ref, os.path.join(out, 'reference-profiles.png'))
    plot_errors(plt, rows, os.path.join(out, 'reference-errors.png'))
    plot_lateral(plt, results, ref, os.path.join(out, 'reference-lateral.png'))
    with open(os.path.join(out, 'report.md'), 'w') as f:
        f.write('\n'.join(report_lines(results, rows, ref, settings)) + '\n')
    return rows


def closer_lines(table):
    """Which method is closer to n_p 1, per metric and n_p."""
    if not table:
        return []
    metrics = [m for m in METRICS if any(t['metric'] == m for t in table)]
    lines = ['', '## Which method is closer to n_p = 1', '',
             'Per metric and n_p: the method whose error is smaller, or a tie '
             'where the two 90% intervals of the seeds\' mean errors overlap '
             '(`closer.csv`; skills against the trivial answers and the '
             'lateral profiles\' correlations with n_p 1 in `summary.csv`).',
             '', '| n_p | ' + ' | '.join(m.replace('_', ' ') for m in metrics)
             + ' |', '|---|' + '---|'*len(metrics)]
    for n_p in sorted({t['n_p'] for t in table}):
        cells = {t['metric']: t['closer'] for t in table if t['n_p'] == n_p}
        lines.append('| %d | %s |' % (n_p, ' | '.join(cells.get(m, '-')
                                                     for m in metrics)))
    return lines + ['']


def floor_of(rows):
    r = [x for x in rows if x['method'] == 'reference']
    return r[0].get('error_axial') if r else None


def report_lines(results, rows, ref, settings):
    floor = floor_of(rows)
    lines = [
        '# The reference study: both methods against n_p = 1', '',
        'Written by `validation/Allrun -bed %s` on %s from %d runs '
        '(%d rank(s) each, %s). Bed: `%s`; every figure '
        'below is what these runs measured; the errors are against the mean '
        'of the %d n_p = 1 seed(s) (scaledmppic.studies.reference says how '
        'each is computed).' % (
            settings.get('bed', 'reference'), datetime.date.today().isoformat(),
            len(results),
            settings.get('ranks', 1),
            machine_share(results), settings.get('case',
                                                 'tutorials/referenceBed'),
            len(ref.runs)), '']
    lines += ['## Errors against n_p = 1', '',
              '| method | n_p | k | seeds | axial eps_s (spread; 90%) | '
              'lateral eps_s | lateral v_p (m/s) | bed height (m) | '
              'p frequency (Hz) | p rms (Pa) | wall s / sim s | CPU s / sim s | '
              'mean step (s) | max mean eps_s | outcome |',
              '|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|']
    for r in rows:
        lines.append('| %s | %d | %.2f | %d | %s (%s; %s) | %s | %s | %s | %s '
                     '| %s | %s | %s | %s | %s | %s |' % (
                         name_of(r['method']), r['n_p'], r['k'],
                         r['seeds'], fmt(r.get('error_axial')),
                         fmt(r.get('error_axial_spread')),
                         fmt(r.get('error_axial_90')),
                         fmt(r.get('error_lateral_eps')),
                         fmt(r.get('error_lateral_vp')),
                         fmt(r.get('error_height')),
                         fmt(r.get('error_pressure_frequency'), '%.2f'),
                         fmt(r.get('error_pressure_rms'), '%.1f'),
                         fmt(r.get('wall_s_per_sim_s'), '%.1f'),
                         fmt(r.get('cpu_s_per_sim_s'), '%.1f'),
                         fmt(r.get('deltaT'), '%.2e'),
                         fmt(r.get('max_mean_eps_s'), '%.3f'), r['outcome']))
    lines += ['', 'The reference row is each n_p = 1 seed against the mean '
              'of the other seeds: the error that noise alone gives (the '
              'floor). Charts: `reference-speed-accuracy.png` (axial error '
              'against CPU time, bars: seed spread), `reference-errors.png` '
              '(every error against n_p), `reference-profiles.png` (axial), '
              '`reference-lateral.png` (eps_s and v_p across the width).', '']
    lines += closer_lines(closer_table(long_rows(rows)))
    lines += reading(rows, floor)
    eq = [r for r in rows if r.get('eq44_reference_n_p')]
    if eq:
        lines += ['Beside it, the paper\'s Eq. 44 as the earlier sweeps used it '
                  '(each method against its own smallest n_p, %s; axial, '
                  'first seed): %s.' % (
                      ', '.join('%s n_p %d' % (name_of(m), n) for m, n in sorted(
                          set((r['method'], r['eq44_reference_n_p'])
                              for r in eq))),
                      '; '.join('%s n_p %d %s' % (name_of(r['method']), r['n_p'],
                                                  fmt(r.get('eq44_self')))
                                for r in eq if r.get('eq44_self') is not None)),
                  '']
    cpu = sum(r.get('cpu_s') or 0 for r in results)/3600
    lines += ['What the completed runs cost: %.2f CPU hours (the solver and '
              'its set-up).' % cpu, '']
    lines += ['## Statistics', '']
    lines += ['| method | n_p | seeds | halves noise | block error | seed '
              'spread | net flux / its error | share of bed cell-time above '
              'alphaPacked | max snapshot eps_s |',
              '|---|---|---|---|---|---|---|---|---|']
    for r in rows:
        if 'halves_noise' not in r:
            continue
        lines.append('| %s | %d | %d | %s | %s | %s | %s | %s | %s |' % (
            name_of(r['method']), r['n_p'], r['seeds'],
            fmt(r['halves_noise']), fmt(r['block_error']),
            fmt(r.get('seed_spread')), fmt(r.get('net_flux_ratio'), '%.2f'),
            fmt(r.get('share_above_packed')),
            fmt(r.get('max_snapshot_eps_s'), '%.3f')))
    lines += ['', 'Noise columns: rms over the bed of the axial profile\'s '
              'standard error from the two halves of the window, from %d time '
              'blocks, and the seed-to-seed standard deviation. Net flux: the '
              'rms over the bed rows of the time-averaged net solids flux '
              'against the rms of its block error (about 1: zero within '
              'noise, the start-up has ended).' % results[0].get('blocks', 5),
              '']
    return lines


def reading(rows, floor):
    """Sentences from the numbers: at each n_p, which method is closer."""
    out = ['## Reading', '']
    if floor is None:
        out += ['One n_p = 1 seed only: no floor yet (the seeds give it).', '']
    else:
        out += ['The floor (n_p = 1 seeds against each other): axial error '
                '%.4f.' % floor, '']
    by_np = {}
    for r in rows:
        if r['method'] in ('none', 'similarity'):
            by_np.setdefault(r['n_p'], {})[r['method']] = r
    for n_p in sorted(by_np):
        pair = by_np[n_p]
        c, s = pair.get('none'), pair.get('similarity')
        if not (c and s):
            continue
        if c['outcome'] != 'ok' or s['outcome'] != 'ok':
            out.append('- n_p %d: classic %s, scaled %s.' % (
                n_p, c['outcome'], s['outcome']))
            continue
        ec, es = c.get('error_axial'), s.get('error_axial')
        if ec is None or es is None:
            continue
        ic = c.get('error_axial_90')
        is_ = s.get('error_axial_90')
        if ic is not None and is_ is not None:
            apart = abs(ec - es) > ic + is_
            how = ('apart beyond their 90%% intervals (%.4f, %.4f)' % (ic, is_)
                   if apart else 'within their 90%% intervals (%.4f, %.4f): '
                   'not separated' % (ic, is_))
        else:
            how = 'one seed each: no interval'
        closer = 'scaled' if es < ec else 'classic'
        out.append('- n_p %d (k %.1f): axial error classic %.4f, scaled %.4f; '
                   'the %s method is closer, %s; cost %.1f and %.1f CPU s '
                   'per simulated s.' % (n_p, c['k'], ec, es, closer, how,
                                         c[COST], s[COST]))
    pairs = cost_at_equal_error(rows)
    if pairs:
        out += ['', 'Cost at equal axial error (the classic method\'s cost '
                'interpolated between its n_p, linear in error and in log '
                'cost):', '']
        for n_p, e, cs, cc in pairs:
            out.append('- scaled n_p %d (error %.4f): %.1f CPU s per '
                       'simulated s; the classic method at that error: %.1f '
                       '(%.2fx)' % (n_p, e, cs, cc, cc/cs))
    pairs = cost_at_equal_error(rows, 'n_p')
    if pairs:
        out += ['', 'n_p at equal axial error (the classic method\'s n_p '
                'interpolated between its runs, linear in error and in log '
                'n_p; the ratio: how many more particles a scaled parcel '
                'carries at that error):', '']
        for n_p, e, _, nc in pairs:
            out.append('- scaled n_p %d (error %.4f): the classic method at '
                       'n_p %.1f (%.2fx)' % (n_p, e, nc, n_p/nc))
    if floor:
        out += ['', 'At equal axial error (the cheapest n_p of each method '
                'within the error; ratio classic/scaled):', '']
        for factor, limit, c, s in equal_error_costs(rows, floor):
            if c and s:
                out.append('- within %.1fx the floor (%.4f): classic n_p %d '
                           '(%.1f), scaled n_p %d (%.1f): %.2fx' % (
                               factor, limit, c['n_p'], c[COST],
                               s['n_p'], s[COST], c[COST]/s[COST]))
            else:
                out.append('- within %.1fx the floor (%.4f): classic %s, '
                           'scaled %s' % (factor, limit,
                                          'n_p %d' % c['n_p'] if c else 'none',
                                          'n_p %d' % s['n_p'] if s else 'none'))
    out.append('')
    return out


def plot_chart(plt, rows, path):
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    floor = floor_of(rows)
    for m in ('none', 'similarity'):
        scored = [r for r in rows if r['method'] == m and r.get('error_axial')
                  is not None]
        sel = [r for r in scored if r['outcome'] == 'ok']
        bad = [r for r in scored if r['outcome'] != 'ok']
        if bad:
            ax.plot([r[COST] for r in bad],
                    [r['error_axial'] for r in bad], 'x', ms=9,
                    color=colour_of(m), label=name_of(m) + ': over-packed')
        x = [r[COST] for r in sel]
        y = [r['error_axial'] for r in sel]
        e = [r.get('error_axial_spread') or 0 for r in sel]
        if sel:
            ax.errorbar(x, y, yerr=e, fmt='o-', color=colour_of(m), capsize=3,
                        label=name_of(m))
        for xi, yi, r in zip(x + [r[COST] for r in bad],
                             y + [r['error_axial'] for r in bad], sel + bad):
            ax.annotate('%d' % r['n_p'], (xi, yi), textcoords='offset points',
                        xytext=(4, 4), fontsize=8, color=colour_of(m))
    if floor:
        ax.axhline(floor, color='k', ls='--', lw=1,
                   label='floor: n_p 1 seeds against each other')
    ref = [r for r in rows if r['method'] == 'reference']
    if ref and ref[0].get(COST):
        ax.axvline(ref[0][COST], color='k', ls=':', lw=1,
                   label='cost of n_p 1')
    ax.set_xscale('log')
    ax.set_yscale('log')
    ax.set_xlabel('CPU seconds per simulated second (log)')
    ax.set_ylabel('axial eps_s error against n_p = 1 (rms, log)')
    ax.set_title('Reference bed: error against cost (labels: n_p)')
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def plot_errors(plt, rows, path):
    keys = [('error_axial', 'axial eps_s'), ('error_lateral_eps',
                                             'lateral eps_s'),
            ('error_lateral_vp', 'lateral v_p (m/s)'),
            ('error_height', 'bed height (m)'),
            ('error_pressure_frequency', 'inlet p frequency (Hz)'),
            ('error_pressure_rms', 'inlet p rms (Pa)')]
    fig, axes = plt.subplots(2, 3, figsize=(11, 6))
    ref = [r for r in rows if r['method'] == 'reference']
    for ax, (key, title) in zip(axes.flat, keys):
        for m in ('none', 'similarity'):
            sel = [r for r in rows if r['method'] == m and r.get(key)
                   is not None and r['outcome'] == 'ok']
            if sel:
                spread_key = ('error_axial_spread' if key == 'error_axial'
                              else key + '_spread')
                ax.errorbar([r['n_p'] for r in sel], [r[key] for r in sel],
                            yerr=[r.get(spread_key) or 0 for r in sel],
                            fmt='o-', color=colour_of(m), capsize=3,
                            label=name_of(m))
        if ref and ref[0].get(key) is not None:
            ax.axhline(ref[0][key], color='k', ls='--', lw=1, label='floor')
        ax.set_xscale('log')
        ax.set_xlabel('n_p')
        ax.set_title(title, fontsize=9)
    axes.flat[0].legend(fontsize=7)
    fig.suptitle('Errors against n_p = 1 (bars: seed spread; over-packed '
                 'runs left out)')
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_profiles(plt, results, ref, path):
    fig, axes = plt.subplots(1, 2, figsize=(9, 4.5), sharey=True)
    for ax, m in zip(axes, ('none', 'similarity')):
        z = np.asarray(ref.runs[0]['z'])
        ax.plot(ref.axial, z, 'k-', lw=2, label='n_p 1 (mean of seeds)')
        sel = sorted((r for r in results if r['model'] == m and r['n_p'] > 1
                      and r['outcome'] == 'ok' and 'axial' in r
                      and r.get('seed') in (None, 1)), key=lambda r: r['n_p'])
        cmap = plt.get_cmap('viridis')
        for i, r in enumerate(sel):
            ax.plot(r['axial'], z, color=cmap(i/max(1, len(sel) - 1)),
                    lw=1, label='n_p %d' % r['n_p'])
        ax.set_title(name_of(m))
        ax.set_xlabel('eps_s (width average, time average)')
        ax.legend(fontsize=7)
    axes[0].set_ylabel('height (m)')
    top = float(np.asarray(ref.runs[0]['z'])[ref.mask].max()) * 1.3
    axes[0].set_ylim(0, top)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def plot_lateral(plt, results, ref, path):
    """eps_s and v_p across the width at each profile height: the reference
    (mean of its seeds) and each method's first-seed runs."""
    heights = [lat['height'] for lat in ref.runs[0]['lateral']]
    fig, axes = plt.subplots(2, len(heights), figsize=(4.5*len(heights), 7),
                             squeeze=False)
    x = np.asarray(ref.runs[0]['x'])
    seed = min_seed(results)
    for col, h in enumerate(heights):
        for row, key in enumerate(('eps', 'vp')):
            ax = axes[row][col]
            ax.plot(x, ref.lateral[col][key], 'k-', lw=2, label='n_p 1')
            for m, style in (('none', '--'), ('similarity', '-')):
                sel = sorted((r for r in results if r['model'] == m
                              and r['n_p'] > 1 and r['outcome'] == 'ok'
                              and 'lateral' in r and r.get('seed') == seed),
                             key=lambda r: r['n_p'])
                for i, r in enumerate(sel):
                    ax.plot(x, r['lateral'][col][key], style, lw=1,
                            color=plt.get_cmap('Reds' if m == 'none'
                                               else 'Blues')(
                                0.35 + 0.65*i/max(1, len(sel) - 1)),
                            label='%s n_p %d' % (name_of(m).split()[0],
                                                 r['n_p']))
            ax.set_title('%s at h = %g m' % ('eps_s' if key == 'eps'
                                             else 'v_p (m/s)', h), fontsize=9)
            ax.set_xlabel('x (m)')
    axes[0][0].legend(fontsize=6, ncol=2)
    fig.suptitle('Lateral profiles against n_p = 1 (dashed: classic, solid: '
                 'scaled; darker: larger n_p)')
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
