# -----------------------------------------------------------------------------
# The reference study's tables across report folders: the step-convergence
# table (timestep.csv, -timestepOf), each method's errors at every step side
# by side, and the exponent table (exponent.csv, -exponentOf), each error
# by the exponent m; a result copied into several folders listed once, the
# n_p 1 rows left out of the methods' (and the fixed-step runs from the
# exponent table); the n_p 1 answer at a fixed step against its adaptive
# seeds, beside their own spread, and any n_p 1 run (another depth: np1.csv,
# -referenceOf) the same way.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import csv
import json
import os

import pytest

from scaledmppic.studies import reference

COLS = ['method', 'exponent', 'n_p', 'k', 'seeds', 'step', 'deltaT_mean',
        'metric', 'error', 'error_90', 'skill', 'correlation',
        'cpu_s_per_sim_s', 'outcome']


def summary(folder, rows, exponents=None):
    """A long summary.csv: rows of (method, n_p, step, deltaT, error), the
    exponent column from exponents (by method; '' without)."""
    os.makedirs(folder)
    with open(os.path.join(folder, 'summary.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(COLS)
        for method, n_p, step, dt, error, *more in rows:
            cost, outcome = (more + [10, 'ok'][len(more):])[:2]
            w.writerow([method, (exponents or {}).get(method, ''), n_p, '', 3,
                        step, dt, 'axial_eps_s', error, 0.001, '', '', cost,
                        outcome])


def test_steps_side_by_side_and_copies_once(tmp_path):
    out, half = str(tmp_path / 'reference'), str(tmp_path / 'scaled-half')
    summary(out, [('reference', 1, 'adaptive', 6.6e-4, 0.001),
                  ('none', 27, 'adaptive', 6.6e-4, 0.026),
                  ('similarity', 27, 'adaptive', 9.6e-4, 0.020)])
    # the half-step folder holds a copy of the classic adaptive result
    summary(half, [('reference', 1, 'adaptive', 6.6e-4, 0.001),
                   ('none', 27, 'adaptive', 6.6e-4, 0.026),
                   ('similarity', 27, 'fixed 0.000481', 4.81e-4, 0.024)])
    rows = reference.write_timestep(out, [half])
    got = [(r['method'], r['step'], r['error'], r['source']) for r in rows]
    assert got == [('none', 'adaptive', '0.026', 'reference'),
                   ('similarity', 'adaptive', '0.02', 'reference'),
                   ('similarity', 'fixed 0.000481', '0.024', 'scaled-half')]
    with open(os.path.join(out, 'timestep.csv')) as f:
        table = list(csv.DictReader(f))
    # the n_p 1 seeds' own spread first, then the three
    assert [(r['method'], r['step']) for r in table] == [
        ('reference', 'adaptive'), ('none', 'adaptive'),
        ('similarity', 'adaptive'), ('similarity', 'fixed 0.000481')]


def test_equal_error_along_each_classic_step(tmp_path):
    """The classic method at its adaptive step and at the scaled method's
    step (fixed, within 5% of its mean), each interpolated at the scaled
    errors: linear in error, log in n_p and in cost. By hand: the scaled
    n_p 27 (0.02) lies halfway between the classic adaptive n_p 8 (0.01,
    64 s) and 27 (0.03, 16 s): n_p sqrt(8*27), cost sqrt(64*16) = 32. The
    scaled n_p 125 (0.036) lies halfway between the classic runs at the
    scaled step, n_p 27 (0.024, 12 s) and 125 (0.048, 6 s): n_p
    sqrt(27*125), cost sqrt(72). The classic half-step run plays no part,
    and an error outside a curve's range gives no row."""
    out, steps = str(tmp_path / 'reference'), str(tmp_path / 'steps')
    summary(out, [('reference', 1, 'adaptive', 6.6e-4, 0.001, 300),
                  ('none', 8, 'adaptive', 6.6e-4, 0.01, 64),
                  ('none', 27, 'adaptive', 6.6e-4, 0.03, 16),
                  ('similarity', 27, 'adaptive', 9.6e-4, 0.02, 10),
                  ('similarity', 125, 'adaptive', 9.0e-4, 0.036, 5),
                  ('none', 343, 'adaptive', 6.1e-4, 0.15, 9, 'over-packed'),
                  ('similarity', 343, 'adaptive', 5.9e-4, 0.15, 11,
                   'over-packed')])
    summary(steps, [('reference', 1, 'adaptive', 6.6e-4, 0.001, 300),
                    ('none', 27, 'fixed 0.00096', 9.6e-4, 0.024, 12),
                    ('none', 27, 'fixed 0.000329', 3.29e-4, 0.0275, 36),
                    ('none', 125, 'fixed 0.0009', 9.0e-4, 0.048, 6)])
    reference.write_timestep(out, [steps])
    with open(os.path.join(out, 'equal-error.csv')) as f:
        got = list(csv.DictReader(f))
    assert [(r['classic_step'], r['n_p']) for r in got] == [
        ('adaptive', '27'), ("the scaled method's", '125')]
    a, b = got
    assert float(a['classic_n_p']) == pytest.approx(216**0.5, rel=1e-5)
    assert float(a['classic_cpu_s_per_sim_s']) == pytest.approx(32, rel=1e-5)
    assert float(a['n_p_ratio']) == pytest.approx(27/216**0.5, rel=1e-5)
    assert float(a['cpu_ratio']) == pytest.approx(3.2, rel=1e-5)
    assert float(b['classic_n_p']) == pytest.approx(3375**0.5, rel=1e-5)
    assert float(b['cpu_ratio']) == pytest.approx(72**0.5/5, rel=1e-5)
    # a folder alone (no -timestepOf): its adaptive curve only
    alone = reference.write_equal_error(out, reference.step_rows(out))
    assert [(r['classic_step'], r['n_p']) for r in alone] == [('adaptive', 27)]


M = {'none': '0', 'similarity': '1', 'power-m0.5': '0.5', 'power-m2': '2'}


def test_errors_by_exponent_in_order_and_copies_once(tmp_path):
    study, power = str(tmp_path / 'reference'), str(tmp_path / 'exponent')
    summary(study, [('reference', 1, 'adaptive', 6.6e-4, 0.001),
                    ('none', 27, 'adaptive', 6.6e-4, 0.026),
                    ('similarity', 27, 'adaptive', 9.6e-4, 0.020),
                    ('none', 27, 'fixed 0.00096', 9.6e-4, 0.024),
                    ('similarity', 125, 'adaptive', 9.0e-4, 0.046)], M)
    # the power runs' folder holds a copy of the study's classic result
    summary(power, [('reference', 1, 'adaptive', 6.6e-4, 0.001),
                    ('none', 27, 'adaptive', 6.6e-4, 0.026),
                    ('power-m2', 27, 'adaptive', 9.6e-4, 0.030),
                    ('power-m0.5', 27, 'adaptive', 8.0e-4, 0.022)], M)
    rows = reference.write_exponent(study, [power])
    got = [(r['n_p'], r['exponent'], r['error'], r['source']) for r in rows]
    assert got == [(27, 0.0, '0.026', 'reference'),
                   (27, 0.5, '0.022', 'exponent'),
                   (27, 1.0, '0.02', 'reference'),
                   (27, 2.0, '0.03', 'exponent'),
                   (125, 1.0, '0.046', 'reference')]
    with open(os.path.join(study, 'exponent.csv')) as f:
        assert len(list(csv.DictReader(f))) == 5
    assert os.path.exists(os.path.join(study, 'exponent.png'))


def kept(folder, name, axial, height, delta_t=None, cpu=300.0, **more):
    """A kept n_p 1 result: the bed (z < 0.1 m) at eps_s axial; more:
    other entries of its result.json (seed, parcels)."""
    z = [0.005 + 0.01*i for i in range(20)]
    prof = [axial if zi < 0.1 else 0.0 for zi in z]
    lat = [dict(height=0.05, eps=[axial, axial], vp=[0.1, -0.1])]
    d = os.path.join(folder, 'runs', 'reference-quick-21x50', name)
    os.makedirs(d)
    with open(os.path.join(d, 'result.json'), 'w') as f:
        json.dump(dict(model='none', n_p=1, outcome='ok', delta_t=delta_t,
                       z=z, axial=prof, axial_blocks=[prof]*5, lateral=lat,
                       bed_height=height, pressure_frequency=5.5,
                       pressure_rms=87.0, end_time=12.0, steps=12000,
                       cpu_s=cpu*12, **more), f)


def test_the_reference_at_half_its_step_against_its_seeds(tmp_path):
    """The n_p 1 run at a fixed step against the mean of the adaptive
    n_p 1 seeds, beside the seeds' own spread. By hand: the seeds' bed at
    eps_s 0.50 and 0.52 (mean 0.51, height 0.100 and 0.102: mean 0.101),
    the half-step run at 0.54 and 0.105: axial error |0.54 - 0.51| = 0.03
    (rms over the bed rows), bed height 0.004 m, one seed: no interval."""
    out, half = str(tmp_path / 'reference'), str(tmp_path / 'reference-dt')
    summary(out, [('reference', 1, 'adaptive', 6.6e-4, 0.001, 377)])
    kept(out, 'none-np1-seed1', 0.50, 0.100)
    kept(out, 'none-np1-seed2', 0.52, 0.102)
    summary(half, [])           # one n_p 1 seed: no error of its own
    kept(half, 'none-np1-dt0.000329-seed1', 0.54, 0.105, 3.29e-4, 700.0)
    # an adaptive copy in the other folder is not a run at another step
    kept(half, 'none-np1-seed1', 0.50, 0.100)
    reference.write_timestep(out, [half])
    with open(os.path.join(out, 'timestep.csv')) as f:
        table = list(csv.DictReader(f))
    got = {(r['metric'], r['step']): r for r in table}
    own = got[('axial_eps_s', 'adaptive')]
    assert (own['error'], own['source']) == ('0.001', 'reference')
    at = got[('axial_eps_s', 'fixed 0.000329')]
    assert float(at['error']) == pytest.approx(0.03, rel=1e-6)
    assert at['error_90'] == '' and at['seeds'] == '1'
    assert float(at['deltaT']) == pytest.approx(1e-3)      # 12 s, 12000 steps
    assert float(at['cpu_s_per_sim_s']) == pytest.approx(700.0)
    assert at['source'] == 'reference-dt'
    h = got[('bed_height', 'fixed 0.000329')]
    assert float(h['error']) == pytest.approx(0.004, rel=1e-6)
    assert float(got[('lateral_eps_s', 'fixed 0.000329')]['error']) == \
        pytest.approx(0.03, rel=1e-6)
    assert ('axial_eps_s', 'fixed 0.0001') not in got


def test_the_reference_at_another_depth_against_its_seeds(tmp_path):
    """np1.csv: an adaptive n_p 1 run of a deeper bed (twice the parcels)
    against the mean of the adaptive seeds, beside their spread; a copy of
    one of the seeds kept beside it is not a run of its own. By hand: the
    seeds at eps_s 0.50 and 0.52 (mean 0.51), the deep run at 0.505: axial
    error 0.005; bed height |0.1015 - 0.101| = 0.0005 m."""
    out, deep = str(tmp_path / 'reference'), str(tmp_path / 'deep-np1')
    summary(out, [('reference', 1, 'adaptive', 6.6e-4, 0.001, 377)])
    kept(out, 'none-np1-seed1', 0.50, 0.100, seed=1, parcels=96467)
    kept(out, 'none-np1-seed2', 0.52, 0.102, seed=2, parcels=96467)
    summary(deep, [])
    kept(deep, 'none-np1-seed1', 0.505, 0.1015, None, 700.0, seed=1,
         parcels=192935)
    # a copy of the shallow seed 2 (as the depth study keeps them)
    os.makedirs(os.path.join(deep, 'copy'))
    kept(os.path.join(deep, 'copy'), 'none-np1-seed2', 0.52, 0.102, seed=2,
         parcels=96467)
    os.rename(os.path.join(deep, 'copy', 'runs', 'reference-quick-21x50',
                           'none-np1-seed2'),
              os.path.join(deep, 'runs', 'reference-quick-21x50',
                           'none-np1-seed2'))
    rows = reference.write_np1(out, [deep])
    with open(os.path.join(out, 'np1.csv')) as f:
        table = list(csv.DictReader(f))
    assert len(table) == len(rows)
    got = {(r['metric'], r['source']): r for r in table}
    own = got[('axial_eps_s', 'reference')]
    assert (own['error'], own['parcels']) == ('0.001', '96467')
    at = got[('axial_eps_s', 'deep-np1')]
    assert float(at['error']) == pytest.approx(0.005, rel=1e-6)
    assert (at['step'], at['parcels'], at['seeds']) == ('adaptive', '192935',
                                                       '1')
    assert float(at['cpu_s_per_sim_s']) == pytest.approx(700.0)
    assert float(got[('bed_height', 'deep-np1')]['error']) == \
        pytest.approx(0.0005, rel=1e-6)
    # the seeds' row first in each metric, and the copy is no row
    assert table[0]['source'] == 'reference'
    deep_rows = [r for r in table if r['source'] == 'deep-np1']
    assert {r['parcels'] for r in deep_rows} == {'192935'}
    assert len([r for r in deep_rows if r['metric'] == 'axial_eps_s']) == 1


def test_the_reference_at_a_quarter_step_against_the_half_step(tmp_path):
    """np1.csv of a report folder measured against the n_p 1 at half its
    step (its only n_p 1 run, at a fixed step, no adaptive seed): another
    folder's n_p 1 at a quarter step against that run. By hand: the
    half-step bed at eps_s 0.54 (height 0.105), the quarter-step one at
    0.535 (0.1046): axial error 0.005, bed height 0.0004 m, one run each:
    no spread of the reference's own and no interval."""
    half, quarter = str(tmp_path / 'against-half'), str(tmp_path / 'quarter')
    summary(half, [])
    kept(half, 'none-np1-dt0.000329-seed1', 0.54, 0.105, 3.29e-4, 800.0,
         seed=1)
    summary(quarter, [])
    kept(quarter, 'none-np1-dt0.0001645-seed1', 0.535, 0.1046, 1.645e-4,
         1600.0, seed=1)
    reference.write_np1(half, [quarter])
    with open(os.path.join(half, 'np1.csv')) as f:
        got = {(r['metric'], r['source']): r for r in csv.DictReader(f)}
    at = got[('axial_eps_s', 'quarter')]
    assert float(at['error']) == pytest.approx(0.005, rel=1e-6)
    assert (at['step'], at['seeds'], at['error_90']) == ('fixed 0.0001645',
                                                         '1', '')
    assert float(got[('bed_height', 'quarter')]['error']) == \
        pytest.approx(0.0004, rel=1e-6)
    assert not [k for k in got if k[1] == 'against-half']
