# -----------------------------------------------------------------------------
# The adaptive time step (adjustTimeStep yes, cloudTimeStep): on small beds
# (14 x 40 cells of 10 mm, fc.make_bed) built so that one limit binds, the
# step follows that limit: the gas Courant number (a 3 m/s inlet), the
# parcels' Courant number (dilute parcels falling in still gas), the packing
# stress (a bed settling without gas: stressGradient's step at which its
# stress is Eq. 26's up to alphaExact) or maxDeltaT. The step never exceeds
# what a limit allows, and writes land on the write times. A 3 m/s inlet
# that the guard stops at a fixed step runs with the adaptive one.
# Figures from postProcessing/cloudTimeStep (the solver's table).
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import csv
import json
import math
import os

import pytest

import casefixtures as fc
from scaledmppic.foamio import read_dat, read_verdict, time_dirs

CONTROL = 'system/controlDict'
LIMIT = {'gas': 0, 'parcel': 1, 'packing-hold': 2, 'packing-exact': 2,
         'maxDeltaT': 3}
# No packing limit in the way of the others: alphaExact far below packing
# (HarrisCrighton's slope at 0.3 allows 0.08 s on these cells) and a loose
# hold of a packed cell (0.9: 9.8e-3 s)
LOOSE = {'subModels/stressGradientCoeffs/alphaExact': 0.3,
         'subModels/stressGradientCoeffs/holdTolerance': 0.9}


def adaptive_bed(path, settings, control, cloud=None, **kw):
    s = {'adjustTimeStep': 'yes'}
    s.update(settings)
    case = fc.make_bed(str(path), settings=s, cloud=cloud, **kw)
    for key, value in control.items():
        fc.foam_set(case, CONTROL, key, value)
    return case


def harris_crighton_slope(alpha, p_solid=10.0, beta=2.0, packed=0.6,
                          eps=1e-7):
    """dtau/dalpha of the tutorials' HarrisCrighton stress (paper Eq. 26)."""
    d = max(packed - alpha, eps*(1 - alpha))
    return p_solid*alpha**beta/d*(beta/alpha + 1/d)


CASES = {
    # a bed settling without gas: only the packing stress limits the step,
    # by holding a packed cell (default holdTolerance 0.02: 1.46e-3 s) ...
    'packing-hold': dict(settings={'inletVelocity': 0, 'maxDeltaT': 0.02},
                         control={'maxCo': 1, 'maxParcelCo': 1},
                         kw=dict(end_time=0.05, write_interval=0.0125)),
    # ... or, with a loose hold, by its stress exact up to alphaExact 0.58
    'packing-exact': dict(settings={'inletVelocity': 0, 'maxDeltaT': 0.02},
                          control={'maxCo': 1, 'maxParcelCo': 1},
                          cloud={'subModels/stressGradientCoeffs/'
                                 'holdTolerance': 0.9},
                          kw=dict(end_time=0.1, write_interval=0.025)),
    # dilute parcels falling through still gas
    'parcel': dict(settings={'inletVelocity': 0, 'maxDeltaT': 0.05},
                   control={'maxCo': 1, 'maxParcelCo': 0.25}, cloud=LOOSE,
                   kw=dict(alpha_s=0.05, end_time=0.15)),
    # a 3 m/s inlet under a 0.2 m bed (300 U_mf)
    'gas': dict(settings={'inletVelocity': 3, 'maxDeltaT': 0.01},
                control={'maxCo': 0.5, 'maxParcelCo': 1}, cloud=LOOSE,
                kw=dict(end_time=0.1, delta_t=5e-3)),
    'maxDeltaT': dict(settings={'inletVelocity': 0, 'maxDeltaT': 2e-4},
                      control={'maxCo': 1, 'maxParcelCo': 1},
                      kw=dict(end_time=0.01)),
}


@pytest.mark.parametrize('limit', sorted(CASES))
def test_step_follows_each_limit(tmp_path, limit):
    spec = CASES[limit]
    kw = dict(delta_t=1e-3)
    kw.update(spec['kw'])
    case = adaptive_bed(tmp_path/limit, spec['settings'], spec['control'],
                        spec.get('cloud'), **kw)
    fc.run(['scaledMPPICFoam'], cwd=case, log='log.scaledMPPICFoam')
    assert read_verdict(case)['outcome'] == 'ok'
    t = read_dat(case, 'cloudTimeStep')
    n = len(t['Time'])
    # (the first steps grow from deltaT; another limit may be the nearest
    # until the flow has developed)
    codes = [int(c) for c in t['limit']][n//2:]
    share = codes.count(LIMIT[limit])/len(codes)
    print('%s: %d steps, share of the later half it set %.2f, last deltaT %g'
          % (limit, n, share, t['deltaT'][-1]))
    assert share > 0.8, codes
    # no step beyond what a limit allows (rows: the next step, and what
    # each limit allows after the step just taken)
    allowed = [min(t[k][i] for k in ('gasLimit', 'parcelLimit',
                                     'packingLimit', 'maxDeltaT'))
               for i in range(n)]
    assert all(dt <= a*(1 + 1e-9) for dt, a in zip(t['deltaT'], allowed))
    control = spec['control']
    if limit == 'gas':
        # the Courant number of each step is the target, within the
        # change of the flow in one step
        co = t['gasCourant'][5:]
        print('gas Courant numbers: largest %.3f, mean %.3f'
              % (max(co), sum(co)/len(co)))
        assert max(co) < 1.5*control['maxCo']
        assert sum(co)/len(co) > 0.8*control['maxCo']
    elif limit == 'parcel':
        co = t['parcelCourant'][5:]
        print('parcel Courant numbers: largest %.3f' % max(co))
        assert max(co) < 1.3*control['maxParcelCo']
    elif limit.startswith('packing'):
        # stressGradient's step: c deltaT/h = maxStressCourant with the
        # wave speed of the least scaled parcels at alphaExact, or the
        # slope that holds a packed cell's weight within holdTolerance
        f = 2000**(-1/3.0)          # similarity, n_p 2000
        exact = 0.25*0.01/math.sqrt(f*harris_crighton_slope(0.58)/2500)
        hold = 0.25*math.sqrt(0.02*0.01/(0.6*9.81))
        expected = hold if limit == 'packing-hold' else exact
        print('packing limit %.6g s, expected %.6g s'
              % (t['packingLimit'][-1], expected))
        assert abs(t['packingLimit'][-1]/expected - 1) < 1e-3
        # the step reaches it (within the shortening to land on writes)
        assert max(t['deltaT']) > 0.85*expected
        # the writes land on the write times
        interval = kw['write_interval']
        assert time_dirs(case)[1:] == ['%g' % (i*interval)
                                       for i in range(1, 5)]
    else:
        # (a step may be shortened to land on the write time)
        assert all(0.97*2e-4 < dt <= 2e-4*(1 + 1e-9) for dt in t['deltaT'])


def test_huge_inlet_velocity_shrinks_the_step(tmp_path):
    """A 3 m/s inlet: at a fixed 5e-3 s the gas Courant number runs past
    the guard's 10 within 0.05 s; the adaptive step from the same 5e-3 s
    shrinks and runs the 0.1 s (the step test 'gas' checks its Courant
    numbers). With a fixed step the table reports the limits and the
    step stays."""
    spec = CASES['gas']
    fixed = adaptive_bed(tmp_path/'fixed', dict(spec['settings'],
                                                adjustTimeStep='no'),
                         spec['control'], spec['cloud'], **spec['kw'])
    rc, _ = fc.run(['scaledMPPICFoam'], cwd=fixed, log='log', check=False)
    verdict = read_verdict(fixed)
    print('fixed step:', verdict)
    assert verdict['outcome'] == 'failed' and verdict['check'] == 'Courant'
    t = read_dat(fixed, 'cloudTimeStep')
    assert all(dt == 5e-3 for dt in t['deltaT'])
    assert max(t['gasLimit']) < 5e-3        # it says the step is too large

    adaptive = adaptive_bed(tmp_path/'adaptive', spec['settings'],
                            spec['control'], spec['cloud'], **spec['kw'])
    fc.run(['scaledMPPICFoam'], cwd=adaptive, log='log')
    assert read_verdict(adaptive)['outcome'] == 'ok'
    t = read_dat(adaptive, 'cloudTimeStep')
    print('adaptive: %d steps, smallest %g s' % (len(t['Time']),
                                                min(t['deltaT'])))
    assert abs(t['Time'][-1] + t['deltaT'][-1] - 0.1) < 1e-6
    assert min(t['deltaT']) < 1e-3


def test_runaway_tracking_is_a_stop_not_a_hang(tmp_path):
    """The 3 m/s inlet at a fixed 5e-3 s moves parcels about a cell per
    step within 0.01 s; with maxCellsPerStep 2 (default 10000) the parcel
    is removed from the tracking (TrackingLimit) instead of followed face by
    face, and the guard stops the run with it named (its velocity and the
    gas velocity there) and a verdict."""
    spec = CASES['gas']
    cloud = dict(spec['cloud'])
    cloud['solution/maxCellsPerStep'] = 2
    case = adaptive_bed(tmp_path/'case', dict(spec['settings'],
                                              adjustTimeStep='no'),
                        spec['control'], cloud, **spec['kw'])
    rc, out = fc.run(['scaledMPPICFoam'], cwd=case, check=False, timeout=120)
    err = out[out.find('FOAM FATAL'):]
    print(err[:900])
    assert rc != 0
    for words in ('The run diverged at time', 'parcel(s) ran away',
                  'maxCellsPerStep 2', 'with velocity',
                  'the gas velocity there'):
        assert words in err, words
    verdict = read_verdict(case)
    assert verdict['outcome'] == 'failed' and verdict['check'] == 'tracking'
    assert 'The tracking ran away' in out     # the warning at the removal


@pytest.mark.quick
def test_adaptive_step_study_tabulates_every_kept_pair(tmp_path):
    """validation/adaptiveStep's table and CSV hold every pair kept in its
    report folder, not only the pairs of the call's -bed and -model (it
    once rewrote the CSV with the call's pairs alone)."""
    out = tmp_path/'out'
    kept = str(out/'runs')
    os.makedirs(kept)
    # kept results of two beds and methods, in the study's form
    z = [0.005*i for i in range(10)]
    for bed, model in ((1, 'none'), (2, 'similarity')):
        for step, dt in (('fixed', 1e-3), ('adaptive', 8e-4)):
            json.dump(dict(
                bed=bed, model=model, end_time=5.0, stats_from=2.0,
                step='fixed 0.001 s' if step == 'fixed' else 'adaptive',
                n_p=1000*bed, outcome='ok', simulated_s=5.0, wall_s=500.0,
                steps=int(5/dt), wall_s_per_sim_s=100.0 + 20*(step == 'fixed'),
                mean_deltaT_s=dt, smallest_deltaT_s=dt,
                limit_share={'gas Courant': 0.0, 'parcel Courant': 0.0,
                             'packing': 1.0, 'maxDeltaT': 0.0},
                largest_smoothed_eps_s=0.6,
                z=z, axial=[0.55 - 0.01*i for i in range(10)],
                axial_noise=[0.01]*10, largest_time_averaged_eps_s=0.58),
                open(os.path.join(kept, 'bed%d-%s-%s.json'
                                  % (bed, model, step)), 'w'))
    pairs = {n[:-len('-fixed.json')] for n in os.listdir(kept)
             if n.endswith('-fixed.json')
             and os.path.exists(os.path.join(
                 kept, n.replace('-fixed', '-adaptive')))}
    assert len(pairs) >= 2
    rc, log = fc.run([os.path.join(fc.ROOT, 'validation', 'adaptiveStep'),
                      '-bed', '1', '-model', 'none', '-reportOnly',
                      '-out', str(out)], cwd=str(tmp_path), check=False)
    assert rc == 0, log
    with open(str(out/'adaptive-step.csv')) as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 2*len(pairs)
    assert ({'bed%s-%s' % (r['bed'], r['model']) for r in rows} == pairs)


@pytest.mark.quick
def test_the_last_step_is_written_whatever_the_fixed_step(tmp_path):
    """A fixed step of 3e-4 s writes every 1e-3 s at the first step past
    each write time (0.9, 2.1 ms), and the run stops within half a step of
    its end, 2.7 ms: OpenFOAM alone ends at 2.7 ms with the last write at
    2.1 ms, the last 0.6 ms unwritten. The solver makes the last step a
    write time; a continued run, whose writes are counted from the time it
    restarts from, ends written too."""
    dt, end = 3e-4, 2.7e-3
    case = fc.make_bed(str(tmp_path/'bed'), end_time=end,
                       write_interval=1e-3, delta_t=dt)
    fc.run_solver(case)
    last = time_dirs(case)[-1]
    assert abs(float(last) - end) <= 0.5*dt, time_dirs(case)
    for field in ('U.air', 'alpha.air',
                  'lagrangian/kinematicCloud/positions'):
        assert os.path.exists(os.path.join(case, last, field)), field
    # the guard's verdict: a run that reached its end, not one stopped
    assert read_verdict(case)['outcome'] == 'ok'
    # continued from 2.7 ms to 5.2 ms: writes at 3.6 and 4.8 ms, then the last
    # step, 5.1 ms
    # (make_bed's ascii writes left caseSettings expanded in controlDict)
    fc.foam_set(case, CONTROL, 'endTime', 5.2e-3)
    fc.run_solver(case)
    last = time_dirs(case)[-1]
    assert abs(float(last) - 5.2e-3) <= 0.5*dt, time_dirs(case)
    assert os.path.exists(os.path.join(case, last, 'U.air'))
    assert read_verdict(case)['outcome'] == 'ok'
