# -----------------------------------------------------------------------------
# The reference study's arithmetic on synthetic runs (no OpenFOAM): errors
# against the mean of the n_p = 1 seeds, the leave-one-out floor, the seed
# spread and its 90% interval, time-block standard errors, the inlet
# pressure's frequency and rms.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import math

import numpy as np
import pytest

from scaledmppic.studies import reference as ref
from scaledmppic import runmeasures as rm

Z = np.linspace(0.0025, 0.2475, 50)


def run(model, n_p, seed, axial, height=0.1, freq=3.0, prms=100.0,
        lateral=None, outcome='ok', bubbles=(0.02, 0.3, 2.0)):
    lat = lateral or [dict(height=0.03, eps=[0.5, 0.5], vp=[0.1, -0.1]),
                      dict(height=0.06, eps=[0.4, 0.4], vp=[0.2, -0.2])]
    d, v, f = bubbles if bubbles else (None, None, 0.0)
    return dict(model=model, n_p=n_p, seed=seed, outcome=outcome,
                bubbles=dict(bubble_diameter_median=d, rise_velocity_median=v,
                             rising_bubbles_per_s=f),
                z=Z.tolist(), axial=list(axial), axial_noise=[0.001]*50,
                axial_blocks=[list(axial)]*5, axial_block_error=[0.002]*50,
                lateral=lat, bed_height=height, pressure_frequency=freq,
                pressure_rms=prms, wall_per_simulated_s=10.0*(1 + 1/n_p),
                steps=1000, end_time=1.0, fail_time=None,
                max_mean_eps_s=0.58, max_snapshot_eps_s=0.62,
                share_above_packed=0.01, net_flux_rms=1e-4,
                net_flux_error_rms=1e-4, wall_s=10.0, cpu_s=9.0, parcels=100)


def profile(level, top=0.1):
    return np.where(Z < top, level, 0.0)


def test_errors_against_the_mean_of_the_reference_seeds():
    refs = [run('none', 1, s, profile(0.50 + 0.01*s)) for s in (1, 2, 3)]
    # reference mean 0.52 in the bed; this run is 0.05 above it everywhere
    r = run('similarity', 27, 1, profile(0.57), height=0.13, freq=2.5,
            prms=90.0)
    rows, reference = ref.summarize(refs + [r])
    row = [x for x in rows if x['method'] == 'similarity'][0]
    assert row['error_axial'] == pytest.approx(0.05)
    assert row['error_height'] == pytest.approx(0.03)
    assert row['error_pressure_frequency'] == pytest.approx(0.5)
    assert row['error_pressure_rms'] == pytest.approx(10.0)
    assert row['error_lateral_eps'] == pytest.approx(0.0)
    # the freeboard (reference eps_s 0) is outside the bed mask
    assert reference.mask.sum() == np.sum(Z < 0.1)


def test_the_floor_is_each_seed_against_the_others():
    levels = (0.50, 0.52, 0.57)
    refs = [run('none', 1, s, profile(v)) for s, v in zip((1, 2, 3), levels)]
    rows, _ = ref.summarize(refs)
    floor = rows[0]
    assert floor['method'] == 'reference' and floor['seeds'] == 3
    loo = [abs(v - np.mean([w for w in levels if w != v])) for v in levels]
    assert floor['error_axial'] == pytest.approx(np.mean(loo))
    assert floor['error_axial_spread'] == pytest.approx(np.std(loo, ddof=1))
    assert floor['error_axial_90'] == pytest.approx(
        2.920*np.std(loo, ddof=1)/math.sqrt(3))


def test_spread_and_interval():
    m, s, i90 = ref.spread([1.0, 2.0, 3.0])
    assert (m, s) == (2.0, 1.0)
    assert i90 == pytest.approx(2.920/math.sqrt(3))
    assert ref.spread([4.0]) == (4.0, None, None)


def test_a_failed_run_is_named_and_not_scored():
    refs = [run('none', 1, 1, profile(0.5)), run('none', 1, 2, profile(0.5))]
    bad = run('similarity', 343, 1, profile(0.9), outcome='failed')
    bad['fail_time'] = 0.34
    rows, _ = ref.summarize(refs + [bad])
    row = [x for x in rows if x['method'] == 'similarity'][0]
    assert row['outcome'].startswith('failed (seed 1) at 0.34')
    assert 'error_axial' not in row and row['seeds'] == 0


def test_no_reference_is_an_error():
    with pytest.raises(ValueError, match='n_p = 1'):
        ref.summarize([run('none', 8, 1, profile(0.5))])


def test_block_standard_error():
    blocks = [[1.0, 2.0], [3.0, 2.0], [5.0, 2.0]]
    se = rm.standard_error(blocks)
    assert se[0] == pytest.approx(2.0/math.sqrt(3)) and se[1] == 0.0
    with pytest.raises(ValueError):
        rm.standard_error([[1.0]])


def test_weighted_blocks():
    t = np.arange(1, 11)*0.1          # steps of 0.1 s over (0, 1]
    v = np.where(t <= 0.5 + 1e-9, 1.0, 3.0)
    assert rm.weighted_blocks(t, np.full(10, 0.1), v, 0.0, 1.0, 2) == \
        pytest.approx([1.0, 3.0])


def test_pressure_frequency_and_rms_of_a_sine_in_noise():
    rng = np.random.default_rng(3)
    t = np.sort(rng.uniform(2, 12, 15000))     # uneven steps, as adaptive
    p = 500 + 40*np.sin(2*math.pi*3.2*t) + rng.normal(0, 10, len(t))
    rms, freq, rms_b, freq_b = rm.pressure_statistics(t, p, 2.0, 12.0)
    assert freq == pytest.approx(3.2, abs=0.1)
    assert all(abs(f - 3.2) < 0.2 for f in freq_b)
    assert rms == pytest.approx(math.sqrt(40**2/2 + 10**2), rel=0.05)
    assert len(rms_b) == 5 and len(freq_b) == 5


def test_sweep_tables_take_the_adaptive_step():
    from scaledmppic.studies import sweepreport
    steps = [5e-4, None, 1e-3]
    assert sorted(steps, key=sweepreport.step_order) == [None, 5e-4, 1e-3]
    assert [sweepreport.step_text(s) for s in steps] == ['0.0005', 'adaptive',
                                                         '0.001']


def test_an_over_packed_run_is_named():
    refs = [run('none', 1, 1, profile(0.5)), run('none', 1, 2, profile(0.5))]
    dense = run('similarity', 343, 1, profile(0.6))
    dense.update(max_mean_eps_s=0.77, share_above_packed=0.17, alpha_packed=0.6)
    rows, _ = ref.summarize(refs + [dense])
    row = [x for x in rows if x['method'] == 'similarity'][0]
    assert row['outcome'].startswith('over-packed: time-averaged eps_s up to 0.770')
    assert row['error_axial'] == pytest.approx(0.1)
    assert [x for x in rows if x['method'] == 'reference'][0]['outcome'] == 'ok'


def test_cost_at_equal_error_interpolates_the_classic_curve():
    """In CPU time: the wall times (here all 100 s, as if the runs had
    shared the cores) play no part."""
    rows = [dict(method='none', n_p=8, outcome='ok', error_axial=0.01,
                 cpu_s_per_sim_s=64.0, wall_s_per_sim_s=100.0),
            dict(method='none', n_p=27, outcome='ok', error_axial=0.03,
                 cpu_s_per_sim_s=16.0, wall_s_per_sim_s=100.0),
            dict(method='similarity', n_p=27, outcome='ok', error_axial=0.02,
                 cpu_s_per_sim_s=10.0, wall_s_per_sim_s=100.0),
            dict(method='similarity', n_p=64, outcome='ok', error_axial=0.05,
                 cpu_s_per_sim_s=5.0, wall_s_per_sim_s=100.0)]
    pairs = ref.cost_at_equal_error(rows)
    # halfway in error between 64 and 16 s: sqrt(64 * 16) = 32 s in log cost
    assert pairs == [(27, 0.02, 10.0, pytest.approx(32.0))]
    # the classic n_p at that error: halfway in log n_p, sqrt(8 * 27)
    assert ref.cost_at_equal_error(rows, 'n_p') == [
        (27, 0.02, 27, pytest.approx(216**0.5))]
    # within 2x a floor of 0.015 (0.03): classic n_p 27, scaled n_p 27
    (_, _, c, s), = [x for x in ref.equal_error_costs(rows, 0.015)
                     if x[0] == 2.0]
    assert (c['n_p'], s['n_p']) == (27, 27)


def test_packing_limit_of_the_selected_model(tmp_path):
    (tmp_path/'constant').mkdir()
    (tmp_path/'constant'/'cloudProperties').write_text(
        'subModels { packingModel stressGradient;\n'
        'explicitCoeffs { particleStressModel { alphaPacked 0.63; } }\n'
        'stressGradientCoeffs { particleStressModel { alphaPacked 0.58; } } }\n')
    assert rm.packing_limit(str(tmp_path)) == 0.58


def test_skill_and_correlation_by_hand():
    """Reference (one seed): axial eps_s 0.5 in the lower half of the bed
    rows, 0.3 in the upper half (mean 0.4, so the flat bed's error is 0.1);
    lateral v_p (0.2, -0.2) and (0.1, -0.1) at the two heights. A run with
    the axial profile 0.05 off everywhere: error 0.05, skill 1 - 0.05/0.1 =
    0.5. Its v_p reversed, (-0.2, 0.2) and (-0.1, 0.1): error 0.4 and 0.2
    against trivial (zero) errors of 0.2 and 0.1, skill 1 - 2 = -1, and
    correlation -1. A zero v_p scores skill 0."""
    n_bed = int(np.sum(Z < 0.1))
    base = np.where(Z < 0.1, 0.3, 0.0)
    base[:n_bed//2] = 0.5
    lat_ref = [dict(height=0.03, eps=[0.5, 0.4], vp=[0.2, -0.2]),
               dict(height=0.06, eps=[0.4, 0.3], vp=[0.1, -0.1])]
    reference = ref.Reference([run('none', 1, 1, base, lateral=lat_ref)])
    lat = [dict(height=0.03, eps=[0.5, 0.4], vp=[-0.2, 0.2]),
           dict(height=0.06, eps=[0.4, 0.3], vp=[-0.1, 0.1])]
    e = ref.errors(run('similarity', 8, 1, np.where(Z < 0.1, base + 0.05, 0),
                       lateral=lat), reference)
    assert e['error_axial'] == pytest.approx(0.05)
    assert e['skill_axial'] == pytest.approx(0.5)
    assert e['error_lateral_vp'] == pytest.approx((0.4 + 0.2)/2)
    assert e['skill_lateral_vp'] == pytest.approx(-1.0)
    assert e['corr_lateral_vp'] == pytest.approx(-1.0)
    assert e['skill_lateral_eps'] == pytest.approx(1.0)
    assert e['corr_lateral_eps'] == pytest.approx(1.0)
    zero = [dict(height=L['height'], eps=L['eps'], vp=[0.0, 0.0])
            for L in lat_ref]
    e0 = ref.errors(run('none', 8, 1, base, lateral=zero), reference)
    assert e0['skill_lateral_vp'] == pytest.approx(0.0)
    assert e0['corr_lateral_vp'] is None       # a flat profile


def test_the_tie_rule():
    """A difference within the two 90% intervals is a tie; beyond them the
    smaller error is closer; without an interval nothing is claimed."""
    assert ref.closer_of((0.026, 0.0002), (0.020, 0.0026)) == 'scaled'
    assert ref.closer_of((0.0115, 0.0020), (0.0100, 0.0068)) == 'tie'
    assert ref.closer_of((0.010, 0.001), (0.025, 0.002)) == 'classic'
    assert ref.closer_of((0.010, None), (0.025, 0.002)) == 'no interval'
    # the edge: a difference equal to the sum of the half-widths ties
    assert ref.closer_of((0.010, 0.002), (0.015, 0.003)) == 'tie'


def test_long_summary_and_closer_table():
    """summary.csv's long form: a row per method, n_p and metric, the
    error's 90% interval from the seeds, the exponent of the method; and
    the closer table built from it."""
    refs = [run('none', 1, s, profile(0.50 + 0.01*s)) for s in (1, 2, 3)]
    runs = ([run('none', 27, s, profile(0.60 + 0.001*s)) for s in (1, 2, 3)]
            + [run('similarity', 27, s, profile(0.53 + 0.001*s))
               for s in (1, 2, 3)])
    rows, _ = ref.summarize(refs + runs)
    long = ref.long_rows(rows)
    axial = {r['method']: r for r in long if r['metric'] == 'axial_eps_s'
             and r['n_p'] == 27}
    # errors 0.081, 0.082, 0.083 (classic): mean 0.082, sd 0.001, 90%
    # half-width 2.920 x 0.001/sqrt(3)
    assert axial['none']['error'] == pytest.approx(0.082)
    assert axial['none']['error_90'] == pytest.approx(2.920*0.001/math.sqrt(3))
    assert axial['none']['exponent'] == 0 and axial['similarity']['exponent'] == 1
    assert axial['similarity']['error'] == pytest.approx(0.012)
    metrics = {r['metric'] for r in long if r['method'] == 'none'}
    assert metrics == set(ref.METRICS)
    table = {t['metric']: t for t in ref.closer_table(long) if t['n_p'] == 27}
    assert table['axial_eps_s']['closer'] == 'scaled'
    assert table['bed_height']['closer'] == 'tie'    # the same, spread 0


def test_bubble_metrics_against_n_p_1():
    """The tracked bubbles' diameter, rise velocity and bubbles per second
    against the mean of the n_p 1 seeds; where n_p 1 found no bubble, no
    diameter or velocity error, and the bubbles per second against its 0."""
    refs = [run('none', 1, s, profile(0.5), bubbles=(0.02 + 0.002*s, 0.3, 2.0))
            for s in (1, 2, 3)]
    r = run('similarity', 27, 1, profile(0.5), bubbles=(0.03, 0.25, 3.5))
    rows, _ = ref.summarize(refs + [r])
    row = [x for x in rows if x['method'] == 'similarity'][0]
    assert row['error_bubble_diameter'] == pytest.approx(0.03 - 0.024)
    assert row['error_rise_velocity'] == pytest.approx(0.05)
    assert row['error_bubbles_per_second'] == pytest.approx(1.5)
    banded = [run('none', 1, s, profile(0.5), bubbles=None) for s in (1, 2)]
    rows, _ = ref.summarize(banded + [r])
    row = [x for x in rows if x['method'] == 'similarity'][0]
    assert 'error_bubble_diameter' not in row
    assert 'error_rise_velocity' not in row
    assert row['error_bubbles_per_second'] == pytest.approx(3.5)
    metrics = {x['metric'] for x in ref.long_rows(rows)
               if x['method'] == 'similarity'}
    assert 'bubbles_per_second' in metrics and 'bubble_diameter' not in metrics
