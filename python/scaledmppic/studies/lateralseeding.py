# -----------------------------------------------------------------------------
# scaledmppic.studies.lateralseeding: what validation/lateralSeeding does (its header lists the
# options and what it writes).
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import csv
import json
import os
import subprocess
import sys
import numpy as np
from .. import foamcase as fc
from .. import modelsets as ms
from .. import runmeasures as rm
from ..foamio import (read_dat, cumulative_over_parts,
                                read_internal, time_dirs, case_setting)
from .. import ROOT
from ..commands import UsageError

HERE = os.path.join(ROOT, 'validation')

CANDIDATES = {'tutorial': None, 'isotropy': ms.isotropy,
              'inletProfile': ms.inlet_profile, 'orifices': ms.orifices,
              'wallFriction': ms.wall_friction,
              'isotropyDamping': ms.isotropy_damping, 'fastGas': ms.fast_gas,
              'wideBed': ms.wide_bed, 'wideFastBed': ms.wide_fast_bed,
              'explicitIsotropy': ms.explicit_isotropy}


def make_and_run(case, candidate, end_time, source, seed=None):
    """A copy of source (the tutorial) at n_p 1 with the candidate's
    change (and the packed bed's seed, when given), run to end_time by its
    Allrun; a case run to an earlier time is continued from its last
    written time; nothing to do when the case has reached end_time."""
    if fc.has_run(case):
        print('lateralSeeding: %s: continuing to %g s in %s'
              % (candidate, end_time, case), flush=True)
        rc, log = fc.continue_to(case, end_time)
    else:
        def change(c):
            if CANDIDATES[candidate]:
                CANDIDATES[candidate](c)
            if seed is not None:
                ms.packed_bed_seed(c, seed)
        fc.copy_changed(source, case, change)
        print('lateralSeeding: running %s to %g s in %s'
              % (candidate, end_time, case), flush=True)
        rc, log = fc.allrun(case, ['-np', '1', '-endTime', str(end_time),
                                   '-noPlots']), 'log.Allrun'
    if rc:
        sys.exit('lateralSeeding: %s stopped (exit %d): see %s in %s'
                 % (candidate, rc, log, case))


def run_label(candidate, seed, mesh='single'):
    """A run's folder: the candidate, its seed unless it is 1 (the
    tutorials' own packedBedDict seed, that the first runs were made with),
    and the source's meshBlocks unless one block (the runs made before the
    meshes were named), so that runs on other blocks of the same cells
    never share a kept result."""
    return '%s%s%s' % (candidate, '' if seed == 1 else '-seed%d' % seed,
                       fc.mesh_tag(mesh))


def kept_results(kept):
    """Every kept window's result in the folder kept, by window, candidate
    and seed (a result kept before seeds or meshes were named has seed 1,
    on one block)."""
    every = []
    for label in sorted(os.listdir(kept)):
        folder = os.path.join(kept, label)
        for name in sorted(os.listdir(folder)) if os.path.isdir(folder) else []:
            if name.startswith('result-') and name.endswith('.json'):
                r = json.load(open(os.path.join(folder, name)))
                r.setdefault('seed', 1)
                r.setdefault('mesh_blocks', 'single')
                if r['candidate'] in CANDIDATES:
                    every.append(r)
    every.sort(key=lambda r: (r['from_s'], list(CANDIDATES).index(
        r['candidate']), r['seed']))
    return every


def window_name(t0, t1):
    return '%g-%g' % (t0, t1)


def per_simulated_second(case, name, column):
    """A cumulative cost column (timeInfo's cpuTime, bedMonitor's wallTime)
    per simulated second over the run's parts that have it."""
    total, simulated = cumulative_over_parts(case, name, column)
    return total/simulated if simulated > 0 else None


def measure(case, t0, t1):
    """The run's figures over [t0, t1] (a dict for result.json)."""
    out = dict(from_s=t0, to_s=t1)
    js = os.path.join(case, 'bubbling-%s.json' % window_name(t0, t1))
    subprocess.run([os.path.join(HERE, 'bubblingCheck'), '-case', case,
                    '-from', str(t0), '-to', str(t1), '-json', js],
                   stdout=subprocess.DEVNULL)
    b = json.load(open(js))
    for k in ('snapshots', 'snapshots_with_bubbles', 'bubbles_per_snapshot',
              'snapshot_pairs',
              'pairs_with_rising_bubble', 'bubble_diameter_median',
              'bubble_diameter_max', 'rise_velocity_median',
              'rising_share_central_half', 'bubbling', 'mean_bed_height_m',
              'bed_weight_Pa', 'mean_inlet_pressure_Pa'):
        out[k] = b.get(k)
    rho = rm.gas_density(case)
    t, _, p = rm.table_window(case, 'inletPressure', 'areaAverage(p)', t0, t1)
    out['pressure_rms_Pa'] = float(np.std(p)*rho)
    f0, share = rm.peak_power_share(t, p, t0, t1)
    out.update(pressure_frequency_Hz=f0, pressure_peak_share=share)
    out['wall_s_per_sim_s'] = per_simulated_second(case, 'bedMonitor',
                                                   'wallTime')
    out['cpu_s_per_sim_s'] = per_simulated_second(case, 'timeInfo',
                                                  'cpuTime')
    out['end_s'] = read_dat(case, 'bedMonitor')['Time'][-1]
    return out


def snapshot_grid(case, t0, n=12):
    """eps_s (ny x nx) at the n snapshots from t0 on."""
    nx, ny = int(case_setting(case, 'nx')), int(case_setting(case, 'ny'))
    times = [t for t in time_dirs(case, t0) if os.path.exists(
        os.path.join(case, t, 'alpha.air'))][:n]
    return times, [1 - np.array(read_internal(
        os.path.join(case, t, 'alpha.air'))).reshape(ny, nx) for t in times]




def run(a):
    """validation/lateralSeeding: what the command does with its options a."""
    tutorial = os.path.join(ROOT, 'tutorials', 'referenceBed')
    if not os.path.isfile(os.path.join(a.case, 'Allrun')):
        raise UsageError('-case %s: not a case with an Allrun (a copy of '
                         'tutorials/referenceBed)' % a.case)
    try:                      # its mesh names its runs (run_label)
        mesh = fc.mesh_blocks(a.case)
    except fc.RunError as e:
        raise UsageError('-case %s' % e)
    same = os.path.realpath(a.case) == os.path.realpath(tutorial)
    for option, value, default in (
            ('-out', a.out, os.path.join(HERE, 'report', 'lateral-seeding')),
            ('-runs', a.runs, os.path.join(HERE, 'runs', 'lateral-seeding'))):
        if not same and os.path.realpath(value) == os.path.realpath(default):
            raise UsageError('-case %s needs its own %s: the default holds '
                             'the tutorial\'s' % (a.case, option))
    kept = os.path.join(a.out, 'runs')
    os.makedirs(kept, exist_ok=True)
    results = {}
    window = window_name(a.t0, a.time)
    for c in a.candidates:
        for seed in a.seeds:
            label = run_label(c, seed, mesh)
            res = os.path.join(kept, label, 'result-%s.json' % window)
            if os.path.exists(res):
                results[label] = json.load(open(res))
                continue
            if a.reportOnly:
                continue
            case = os.path.join(a.runs, label)
            make_and_run(case, c, a.time, a.case, seed)
            r = measure(case, a.t0, a.time)
            r.update(candidate=c, seed=seed, mesh_blocks=mesh)
            os.makedirs(os.path.dirname(res), exist_ok=True)
            json.dump(r, open(res, 'w'), indent=1)
            results[label] = r
    if not results:
        sys.exit('lateralSeeding: no result yet in %s' % kept)
    cols = ['candidate', 'seed', 'from_s', 'to_s', 'bubbling',
            'snapshots_with_bubbles', 'snapshots', 'bubbles_per_snapshot',
            'pairs_with_rising_bubble', 'snapshot_pairs',
            'bubble_diameter_median', 'bubble_diameter_max',
            'rising_share_central_half', 'rise_velocity_median',
            'pressure_rms_Pa', 'pressure_frequency_Hz', 'pressure_peak_share',
            'mean_bed_height_m', 'cpu_s_per_sim_s', 'wall_s_per_sim_s',
            'mesh_blocks']
    every = kept_results(kept)
    with open(os.path.join(a.out, 'summary.csv'), 'w', newline='') as f:
        w = csv.DictWriter(f, fieldnames=cols, extrasaction='ignore')
        w.writeheader()
        for r in every:
            w.writerow(r)
    for c, r in results.items():
        print('%-13s bubbling %-5s bubbles/snapshot %.2f  median d %.3f m  '
              'central share %s  p rms %.1f Pa  peak %.2f Hz holding %.2f '
              'of the power' % (c, r['bubbling'], r['bubbles_per_snapshot'],
                                r['bubble_diameter_median'] or 0,
                                r['rising_share_central_half'],
                                r['pressure_rms_Pa'],
                                r['pressure_frequency_Hz'],
                                r['pressure_peak_share']))
    # the window's charts show every candidate kept for it, not only the
    # ones of this call
    plots(a, {run_label(r['candidate'], r['seed'],
                        r.get('mesh_blocks', 'single')): r for r in every
              if abs(r['from_s'] - a.t0) < 1e-9 and abs(r['to_s'] - a.time) < 1e-9})


def plots(a, results):
    try:
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        print('lateralSeeding: no matplotlib; no charts')
        return
    runs = [c for c in results if os.path.isdir(os.path.join(a.runs, c))]
    if not runs:
        return
    fig, axes = plt.subplots(len(runs), 12, figsize=(13, 2.6*len(runs)),
                             squeeze=False)
    for row, c in zip(axes, runs):
        times, grids = snapshot_grid(os.path.join(a.runs, c),
                                     results[c]['to_s'] - 0.6)
        for ax, t, g in zip(row, times, grids):
            ax.imshow(g[:30], origin='lower', vmin=0, vmax=0.6, cmap='viridis')
            ax.set_title('%s s' % t, fontsize=7)
            ax.set_xticks([])
            ax.set_yticks([])
        row[0].set_ylabel(c, fontsize=9)
    fig.suptitle('eps_s, %s at n_p 1, snapshots 0.05 s apart '
                 '(lower 0.15 m), the end of the window %g-%g s'
                 % (os.path.basename(os.path.realpath(a.case)), a.t0, a.time))
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, 'snapshots-%s.png'
                             % window_name(a.t0, a.time)), dpi=90)
    fig, ax = plt.subplots(figsize=(6, 3.5))
    for c in runs:
        case = os.path.join(a.runs, c)
        r = results[c]
        t, _, p = rm.table_window(case, 'inletPressure', 'areaAverage(p)',
                                  r['from_s'], r['to_s'])
        grid = np.arange(r['from_s'], r['to_s'], 1e-3)
        q = np.interp(grid, t, p)*rm.gas_density(case)
        q -= q.mean()
        f = np.fft.rfftfreq(len(q), 1e-3)
        s = np.abs(np.fft.rfft(q*np.hanning(len(q))))**2
        keep = (f > 0.25) & (f < 20)
        ax.semilogy(f[keep], s[keep], label='%s (%.2f of the power at %.1f Hz)'
                    % (c, r['pressure_peak_share'], r['pressure_frequency_Hz']))
    ax.set_xlabel('frequency (Hz)')
    ax.set_ylabel('inlet pressure power (Pa$^2$, arbitrary scale)')
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, 'pressure-%s.png'
                             % window_name(a.t0, a.time)), dpi=100)
    print('wrote %s' % a.out)
