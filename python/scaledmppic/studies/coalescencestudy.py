# -----------------------------------------------------------------------------
# scaledmppic.studies.coalescencestudy: what validation/coalescenceStudy does
# (its header lists the options and what it writes).
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import argparse
import csv
import json
import os
import shutil
import subprocess

import numpy as np

from .. import ROOT
from .. import bedprofiles
from .. import foamcase as fc
from .. import modelsets as ms
from .. import runmeasures as rm
from ..commands import UsageError
from ..foamio import (case_setting, cumulative_over_parts, dict_number,
                      read_verdict, time_dirs, variant_setting)
from . import sweep

HERE = os.path.join(ROOT, 'validation')
# m: the core-annulus heights by bed: the paper's 0.3 and 0.5 m of bed 1
# (Figs. 4-5), and on bed 2 also its profile height 0.75 m
HEIGHTS = {'1': (0.3, 0.5), '2': (0.3, 0.5, 0.75)}
# the study's window (s): the run's end and the start of its averages; a run
# made over another (e.g. the paper's 25 s from 10) is named by it
TIME, STATS_FROM = 10.0, 3.0

# candidate -> the change of the tutorial (None: as shipped)
CANDIDATES = {
    'tutorial': None,
    'isotropy': ms.isotropy,
    'isotropyDamping': ms.isotropy_damping,
    'explicitIsotropy': ms.explicit_isotropy,
    'cellSolids': ms.cell_solids,
    'basicAveraging': ms.basic_averaging,
    'alphaPacked': ms.alpha_packed,
    'wallFriction': ms.wall_friction,
    'pSolid1': lambda case: ms.solid_stress(case, pSolid=1),
    'pSolid100': lambda case: ms.solid_stress(case, pSolid=100),
    'beta3': lambda case: ms.solid_stress(case, beta=3),
    'WenYu2.65': ms.drag_exponent,
    'HdTwoPhase': ms.two_phase_hd,
    'mirroredMesh': ms.mirrored_mesh,
    'cellGasVelocity': ms.cell_gas_velocity,
    'evenDualSolids': ms.even_dual_solids,
    'alternatingColumns': ms.alternating_columns,
}


def candidate(name):
    """-candidates' type: one candidate, or several joined by '+' (e.g.
    alternatingColumns+isotropy: the changes one after the other, in that
    order). The tutorial itself joins nothing."""
    parts = name.split('+')
    unknown = [p for p in parts if p not in CANDIDATES]
    if unknown:
        raise argparse.ArgumentTypeError(
            'unknown candidate %s in %r: allowed %s, or several of them '
            'joined by +' % (', '.join(map(repr, unknown)), name,
                             ', '.join(CANDIDATES)))
    if len(parts) > 1 and 'tutorial' in parts:
        raise argparse.ArgumentTypeError(
            '%r: the tutorial is what the changes change; join only changes'
            % name)
    if len(set(parts)) < len(parts):
        raise argparse.ArgumentTypeError('%r names a change twice' % name)
    return name


def apply_candidate(name, case):
    """The changes of a candidate (one, or several joined by '+') on a copy
    of the tutorial, in order."""
    for part in name.split('+'):
        if CANDIDATES[part]:
            CANDIDATES[part](case)


SUMMARY = ['case', 'candidate', 'grid', 'n_p', 'method', 'window_s',
           'bubble_d_by_band', 'central_share', 'core_vp_03', 'core_vp_03_err',
           'wall_vp_03', 'wall_vp_03_err', 'core_vp_05', 'core_vp_05_err',
           'wall_vp_05', 'wall_vp_05_err', 'bed_height', 'p_rms',
           'cpu_s_per_sim_s', 'outcome',
           # beyond the columns asked: what the verdicts rest on
           'bubbling', 'bubbles_by_band', 'growth_ratio', 'growth_confidence',
           'grows', 'darton_by_band', 'core_annulus_03', 'core_annulus_05',
           'bed_height_error', 'p_rms_error', 'stats_s', 'seed',
           # bed 2's profile height
           'core_vp_075', 'core_vp_075_err', 'wall_vp_075', 'wall_vp_075_err',
           'core_annulus_075',
           # the tracking's pairs: snapshot intervals a pair spans, the
           # slowest rise counted (kept before the stride existed: 1, a
           # cell per snapshot interval)
           'pair_stride', 'rise_threshold_m_s',
           # each wall apart (the outer quarter of the width on each side):
           # v_p and eps_s at 0.3 and 0.5 m
           'left_vp_03', 'left_vp_03_err', 'right_vp_03', 'right_vp_03_err',
           'left_eps_03', 'left_eps_03_err', 'right_eps_03',
           'right_eps_03_err',
           'left_vp_05', 'left_vp_05_err', 'right_vp_05', 'right_vp_05_err',
           'left_eps_05', 'left_eps_05_err', 'right_eps_05',
           'right_eps_05_err',
           # what the v_p columns are from: the parcels' displacements, or
           # (runs made before solidsFields wrote those) their velocity
           'vp_from',
           # the METIS ranks it ran on (kept before -ranks existed: 1)
           'ranks']


def height_tag(h):
    """A height's tag in the column names: '03' for 0.3 m, '075' for
    0.75 m."""
    tenths = round(10*h)
    if abs(10*h - tenths) < 1e-9:
        return '%02d' % tenths
    return '%03d' % round(100*h)


class RunFailed(Exception):
    """The solver stopped before the end (the guard's verdict, if any)."""


class Case:
    """One candidate's run: a copy of the bed's tutorial with the change,
    run with coarse writes to the fine window, then continued with fine
    writes (the snapshots the bubble tracking pairs) to the end."""

    def __init__(self, a, candidate, seed=1):
        self.a, self.candidate, self.seed = a, candidate, seed
        # the run by bed, grid variant, the tutorial's mesh (unnamed for
        # one block), method, n_p, candidate, the packed bed's seed
        # (unnamed for 1, the tutorials' own) and its window (unnamed for
        # the study's own)
        own = abs(a.time - TIME) < 1e-9 and abs(a.statsFrom - STATS_FROM) < 1e-9
        self.name = '%s-%s%s-%s-np%d-%s%s%s' % (
            sweep.bed_tag(a.bed), a.variant,
            fc.mesh_tag(fc.mesh_blocks(sweep.tutorial_dir(a.bed))),
            a.model, a.np, candidate,
            '' if seed == 1 else '-seed%d' % seed,
            '' if own else '-stats%g-%gs' % (a.statsFrom, a.time))
        self.case = os.path.join(a.runs, self.name)
        self.kept = os.path.join(a.out, 'runs', self.name, 'result.json')
        self.fine_from = a.time - a.window

    def result(self):
        """The kept result, or None. One made over another window (a
        -window or -fine of another call) is refused, never reused."""
        if not os.path.exists(self.kept):
            return None
        res = json.load(open(self.kept))
        a = self.a
        for key, want in (('window_s', '%g-%g' % (self.fine_from, a.time)),
                          ('stats_s', '%g-%g' % (a.statsFrom, a.time))):
            if res.get(key) not in (None, want):
                raise SystemExit(
                    'coalescenceStudy: %s has %s %s and this call asks %s: '
                    'give another -out, or remove that result'
                    % (self.kept, key, res[key], want))
        return res

    def change(self, case):
        """The candidate's change, the seed, and the averages (fieldAverage)
        from -statsFrom: the blocks of runmeasures count from there."""
        apply_candidate(self.candidate, case)
        ms.packed_bed_seed(case, self.seed)
        fc.foam_set(case, 'system/caseSettings',
                    '%s/statsStart' % self.a.variant, self.a.statsFrom)

    def run(self):
        """Make the case (or continue it from its last written time) and
        run it to the end."""
        a = self.a
        if not fc.has_run(self.case):
            fc.copy_changed(sweep.tutorial_dir(a.bed), self.case, self.change)
            print('coalescenceStudy: %s: running to %g s in %s'
                  % (self.name, self.fine_from, self.case), flush=True)
            rc = fc.allrun(self.case, ['-' + a.variant, '-np', str(a.np),
                                       '-model', a.model, '-endTime',
                                       repr(self.fine_from), '-ranks',
                                       str(a.ranks), '-noPlots'])
            if rc:
                self.failed(rc, 'log.Allrun')
        for end, interval in ((self.fine_from, None), (a.time, a.fine)):
            last = float(fc.latest_time(self.case))
            if last >= end - 1e-9:
                continue
            print('coalescenceStudy: %s: continuing from %g to %g s'
                  % (self.name, last, end), flush=True)
            rc, log = fc.continue_to(self.case, end, interval)
            if rc:
                self.failed(rc, log)

    def failed(self, rc, log):
        """Raise RunFailed with what the divergence guard said (or the exit
        code and the log)."""
        v = read_verdict(self.case) or {}
        if v.get('outcome') == 'failed':
            raise RunFailed('failed at %s s: %s' % (
                v.get('time'), v.get('message', '').split('\n')[0].rstrip('.')))
        raise RunFailed('crashed (exit %d, see %s)' % (rc, log))

    def measure(self):
        """The figures of the summary from what the run wrote."""
        a = self.a
        js = os.path.join(self.case, 'bubbling.json')
        subprocess.run([os.path.join(HERE, 'bubblingCheck'), '-case',
                        self.case, '-from', repr(self.fine_from), '-to',
                        repr(a.time), '-json', js], stdout=subprocess.DEVNULL)
        b = json.load(open(js))
        try:
            m = rm.measure(self.case, a.statsFrom, a.time,
                           list(HEIGHTS[a.bed]))
        except ValueError as e:
            raise SystemExit('coalescenceStudy: %s: %s (a longer -time or '
                             'an earlier -statsFrom)' % (self.candidate, e))
        rho = rm.gas_density(self.case)
        coal = b.get('coalescence') or {}
        out = dict(case=self.name, candidate=self.candidate, seed=self.seed,
                   grid='%dx%d' % (case_setting(self.case, 'nx'),
                                   case_setting(self.case, 'ny')),
                   n_p=a.np, method=a.model,
                   window_s='%g-%g' % (self.fine_from, a.time),
                   stats_s='%g-%g' % (a.statsFrom, a.time),
                   bubbling=b.get('bubbling'),
                   bubble_d=coal.get('bubble_d_by_band'),
                   bubbles_by_band=coal.get('band_bubbles'),
                   central_share=b.get('rising_share_central_half'),
                   growth_ratio=coal.get('growth_ratio'),
                   growth_confidence=coal.get('growth_confidence'),
                   grows=coal.get('grows'),
                   darton=(b.get('correlation') or {}).get('d_by_band'),
                   bed_height=m['bed_height'],
                   bed_height_error=m['bed_height_error'],
                   p_rms=m['pressure_rms']*rho,
                   p_rms_error=m['pressure_rms_error']*rho,
                   solids_flux=m['solids_flux'],
                   bubbling_check=b)
        for lat in m['lateral']:
            tag = height_tag(lat['height'])
            ca = rm.core_annulus(lat['vp'], lat['vp_error'])
            out.update({'core_vp_' + tag: ca['core_vp'],
                        'core_vp_%s_err' % tag: ca['core_vp_error'],
                        'wall_vp_' + tag: ca['wall_vp'],
                        'wall_vp_%s_err' % tag: ca['wall_vp_error'],
                        'core_annulus_' + tag: ca['pattern']})
            for field, err, name in (('vp', 'vp_error', 'vp'),
                                     ('eps', 'eps_error', 'eps')):
                lv, le, rv, re_ = rm.wall_sides(lat[field], lat[err])
                out.update({'left_%s_%s' % (name, tag): lv,
                            'left_%s_%s_err' % (name, tag): le,
                            'right_%s_%s' % (name, tag): rv,
                            'right_%s_%s_err' % (name, tag): re_})
        cpu, simulated = cumulative_over_parts(self.case, 'timeInfo',
                                               'cpuTime')
        # timeInfo is the master's CPU time; the other ranks spend about as
        # much (MPI waits busily), so the run's is that times the ranks
        ranks = max(1, fc.decomposed_ranks(self.case))
        out['ranks'] = ranks
        out['cpu_s_per_sim_s'] = (ranks*cpu/simulated if simulated > 0
                                  else None)
        return out

    def remeasure(self):
        """Measure a finished run again from its case folder (after a change
        of what is measured); its CPU time is kept when the case has none.
        Says so and does nothing when the run or its folder is gone."""
        old = self.result()
        finished = bool(old) and old.get('outcome', 'ok') == 'ok'
        if not (finished and os.path.isdir(self.case)):
            print('coalescenceStudy: %s: %s, not measured again'
                  % (self.name, 'no folder ' + self.case if finished
                     else 'no finished run'), flush=True)
            return False
        res = self.measure()
        res['outcome'] = 'ok'
        if res.get('cpu_s_per_sim_s') is None:
            res['cpu_s_per_sim_s'] = old.get('cpu_s_per_sim_s')
        self.save(res)
        b = res['bubbling_check']
        print('coalescenceStudy: %s measured again: bubbling %s (was %s), '
              'rising in %d of %d pairs of %d intervals'
              % (self.name, res['bubbling'], old.get('bubbling'),
                 b['pairs_with_rising_bubble'], b['snapshot_pairs'],
                 b['pair_stride']), flush=True)
        return True

    def save(self, res):
        os.makedirs(os.path.dirname(self.kept), exist_ok=True)
        json.dump(res, open(self.kept, 'w'), indent=1)

    def keep_snapshots(self):
        """The run's eps_s at six written times towards its end
        (bin/bedProfiles' snapshots.png), kept beside its result: what the
        bubbles look like, where the figures say how large."""
        try:
            bedprofiles.run(argparse.Namespace(case=self.case, snapshots=6))
        except (SystemExit, OSError, ValueError) as e:
            print('coalescenceStudy: %s: no snapshots kept (%s)'
                  % (self.name, e), flush=True)
            return
        shutil.copy(os.path.join(self.case, 'profiles', 'snapshots.png'),
                    os.path.join(os.path.dirname(self.kept),
                                 'snapshots.png'))


def joined(values, digits=4):
    """Figures ;-separated, bottom to top ('' for a band without any)."""
    return ';'.join('' if v is None else '%.*g' % (digits, v)
                    for v in values or [])


# the summary's name of a result's solids flux field
VP_FROM = {rm.CLOUD + ':alphasUDisplacement': 'displacement',
           rm.CLOUD + ':alphasU': 'parcelVelocity'}


def summary_row(r):
    row = {k: ('%.4g' % r[k] if isinstance(r.get(k), float) else r.get(k))
           for k in SUMMARY}
    row['outcome'] = r.get('outcome', 'ok')
    row['seed'] = r.get('seed', 1)      # kept before seeds were named: 1
    row['ranks'] = r.get('ranks', 1)
    row['bubble_d_by_band'] = joined(r.get('bubble_d'))
    row['bubbles_by_band'] = joined(r.get('bubbles_by_band'))
    row['darton_by_band'] = joined(r.get('darton'))
    # a failed run measured no v_p
    row['vp_from'] = (VP_FROM[r.get('solids_flux', rm.CLOUD + ':alphasU')]
                      if row['outcome'] == 'ok' else None)
    b = r.get('bubbling_check') or {}
    if b:
        stride = b.get('pair_stride', 1)
        threshold = b.get('rise_threshold_m_s')
        if threshold is None:
            threshold = cell_height(r)/(stride*b['snapshot_interval_s'])
        row['pair_stride'] = stride
        row['rise_threshold_m_s'] = '%.4g' % threshold
    return row


def cell_height(r):
    """The cell height (m) of a kept result's run, from its bed's
    tutorial and the grid it names."""
    bed = r['case'].split('-')[0][len('bed'):]
    ny = int(r['grid'].split('x')[1])
    return case_setting(sweep.tutorial_dir(bed), 'height')/ny


def kept_results(out):
    folder = os.path.join(out, 'runs')
    names = sorted(os.listdir(folder)) if os.path.isdir(folder) else []
    res = [json.load(open(os.path.join(folder, n, 'result.json')))
           for n in names if os.path.exists(os.path.join(folder, n,
                                                         'result.json'))]
    order = list(CANDIDATES)
    return sorted(res, key=lambda r: (r['grid'], r['n_p'],
                                      order.index(r['candidate'])
                                      if r['candidate'] in order else 99,
                                      r.get('seed', 1)))


# The set chosen at the end, as the runs that measured it, one for each bed
# and grid: no candidate met the measure (bubbles growing 1.5 times with
# the core-annulus beyond twice its errors in one run), so the tutorials
# keep their own set (README, "Validation"); on the paper's grid at the
# full variant's own n_p (100: there n_p 400 hardly bubbled). summary.csv
# repeats these runs' rows last, as the candidate 'chosen'.
CHOSEN_RUNS = ('bed1-quick-similarity-np1000-tutorial',
               'bed2-quick-similarity-np4000-tutorial',
               'bed1-full-similarity-np100-tutorial-stats2.5-5s')


def write_summary(out, results):
    path = os.path.join(out, 'summary.csv')
    with open(path, 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=SUMMARY)
        w.writeheader()
        for r in results:
            w.writerow(summary_row(r))
        for r in results:
            if r['case'] in CHOSEN_RUNS:
                w.writerow(dict(summary_row(r), candidate='chosen'))
    return path


def check(a):
    if a.window <= 0 or a.time - a.window <= a.statsFrom:
        raise UsageError('-window must be positive and the fine window must '
                         'start after -statsFrom (%g s): -time %g -window %g'
                         % (a.statsFrom, a.time, a.window))
    if not 0 < a.fine <= a.window/10:
        raise UsageError('-fine %g: the snapshots of the fine window must be '
                         'at least ten over its %g s' % (a.fine, a.window))
    if a.np < 1:
        raise UsageError('-np must be a positive whole number')
    if getattr(a, 'ranks', 1) < 1:
        raise UsageError('-ranks must be a positive whole number')


def tutorial_n_p(bed, variant='quick'):
    """The n_p the bed's tutorial runs its variant at, as its Allrun: the
    variant's nParticle, else its initial bed's."""
    tutorial = sweep.tutorial_dir(bed)
    n_p = variant_setting(tutorial, variant, 'nParticle')
    if n_p is None:
        n_p = dict_number(os.path.join(tutorial, 'constant',
                                       'cloudProperties'), 'nParticle')
    return int(n_p)


def run(a):
    """validation/coalescenceStudy: what the command does with its options a."""
    if a.np is None:
        a.np = tutorial_n_p(a.bed, a.variant)
    check(a)
    os.makedirs(a.out, exist_ok=True)
    for c, seed in [(c, s) for c in a.candidates for s in a.seeds]:
        case = Case(a, c, seed)
        if a.remeasure:
            case.remeasure()
            continue
        if case.result() or a.reportOnly:
            continue
        try:
            case.run()
        except RunFailed as e:
            # a result too: the candidate cannot run this bed
            res = dict(case=case.name, candidate=c, seed=seed,
                       grid='%dx%d' % (case_setting(case.case, 'nx'),
                                       case_setting(case.case, 'ny')),
                       n_p=a.np, method=a.model, outcome=str(e))
            case.save(res)
            print('coalescenceStudy: %s: %s' % (case.name, e), flush=True)
            write_summary(a.out, kept_results(a.out))
            continue
        res = case.measure()
        res['outcome'] = 'ok'
        case.save(res)
        case.keep_snapshots()
        # measured: the parcels of every time but the last go (the measures
        # read fields only; the last time continues the run), a few GB a
        # run on the paper's grid
        sweep.prune_clouds(case.case)
        print('coalescenceStudy: %s: bubbles %s by fifth (m), grows %s '
              '(%.2f), core-annulus at 0.3 / 0.5 m %s / %s'
              % (case.name, joined(res['bubble_d'], 3), res['grows'],
                 res['growth_ratio'] or float('nan'),
                 res.get('core_annulus_03'), res.get('core_annulus_05')),
              flush=True)
        write_summary(a.out, kept_results(a.out))   # after every run
    results = kept_results(a.out)
    if not results:
        raise SystemExit('coalescenceStudy: no result yet in %s' % a.out)
    print('wrote %s (%d runs)' % (write_summary(a.out, results),
                                  len(results)))
    plot(a.out, results)


def plot(out, results):
    """Bubble diameter against height per run, beside Darton's."""
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        print('coalescenceStudy: no matplotlib; no chart')
        return
    # one panel per grid (bed), a colour per run, Darton's line in each
    grids = []
    for r in results:
        if r.get('bubble_d') and r['grid'] not in grids:
            grids.append(r['grid'])
    if not grids:
        return
    # the legends go below the panels, where they hide no line: room for
    # the longest, two columns of entries
    most = max(sum(1 for r in results if r['grid'] == g) for g in grids)
    fig, axes = plt.subplots(1, len(grids), squeeze=False,
                             figsize=(5.5*len(grids), 4.5 + 0.1*(most + 1)))
    colours = plt.get_cmap('tab20').colors
    for ax, grid in zip(axes[0], grids):
        runs = [r for r in results if r['grid'] == grid]
        first_window = runs[0].get('window_s')     # others are labelled
        shown = False
        for i, r in enumerate(runs):
            b = r.get('bubbling_check', {}).get('coalescence') or {}
            h, d = b.get('band_mid_heights_m'), r.get('bubble_d')
            if not h or not d:
                continue
            pts = [(x, 100*y) for x, y in zip(h, d) if y is not None]
            if pts:
                ax.plot(*zip(*pts), 'o-', color=colours[i % len(colours)],
                        label='%s, n_p %d%s%s' % (
                            r['candidate'], r['n_p'],
                            '' if (r.get('seed') or 1) == 1
                            else ', seed %d' % r['seed'],
                            '' if r.get('window_s') == first_window
                            else ', %s s' % r.get('window_s')))
            if r.get('darton') and not shown:
                ax.plot(h, [100*y for y in r['darton']], 'k--', lw=2,
                        label='Darton et al. (1977)')
                shown = True
        ax.set_title('%s cells' % grid)
        ax.set_xlabel('height of the fifth of the bed (m)')
        ax.set_ylabel('median bubble diameter (cm)')
        ax.set_ylim(bottom=0)
        ax.legend(fontsize=6.5, ncol=2, loc='upper left',
                  bbox_to_anchor=(0, -0.15))
    fig.savefig(os.path.join(out, 'bubble-diameter.png'), dpi=100,
                bbox_inches='tight')
