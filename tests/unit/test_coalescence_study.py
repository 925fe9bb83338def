# -----------------------------------------------------------------------------
# validation/coalescenceStudy's summary: the columns the bed-physics issue
# asks for, in its order, the diameters by band bottom to top, and options
# that cannot make a fine window refused with the reason.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import argparse
import csv
import json
import os

import pytest

from scaledmppic.commands import UsageError
from scaledmppic.studies import coalescencestudy as cs

CHOSEN = cs.CHOSEN_RUNS     # before the fixture below empties it

ASKED = ['case', 'candidate', 'grid', 'n_p', 'method', 'window_s',
         'bubble_d_by_band', 'central_share', 'core_vp_03', 'core_vp_03_err',
         'wall_vp_03', 'wall_vp_03_err', 'core_vp_05', 'core_vp_05_err',
         'wall_vp_05', 'wall_vp_05_err', 'bed_height', 'p_rms',
         'cpu_s_per_sim_s']


@pytest.fixture(autouse=True)
def no_chosen_runs(monkeypatch):
    """The made-up results here are not the chosen set's runs (its own
    tests name them)."""
    monkeypatch.setattr(cs, 'CHOSEN_RUNS', ())


def options(tmp_path, **kw):
    a = dict(bed='1', variant='quick', np=1000, model='similarity',
             candidates=['tutorial'], time=10.0, statsFrom=3.0, window=2.0,
             fine=0.02, seeds=[1], runs=str(tmp_path / 'runs'),
             out=str(tmp_path / 'out'),
             reportOnly=True, remeasure=False, ranks=1)
    a.update(kw)
    return argparse.Namespace(**a)


def kept(out, candidate, n_p, d, seed=None):
    """A kept result; without a seed, as kept before seeds were named."""
    r = dict(case='bed1-quick-similarity-np%d-%s%s' % (
        n_p, candidate, '' if seed is None else '-seed%d' % seed),
             candidate=candidate,
             grid='28x200', n_p=n_p, method='similarity', window_s='8-10',
             bubble_d=d, bubbles_by_band=[0, 3, 5, 4, 2], central_share=0.9,
             core_vp_03=0.02, core_vp_03_err=0.004, wall_vp_03=-0.01,
             wall_vp_03_err=0.003, core_vp_05=0.01, core_vp_05_err=0.004,
             wall_vp_05=-0.002, wall_vp_05_err=0.003, bed_height=0.55,
             p_rms=120.0, cpu_s_per_sim_s=60.0, grows=False,
             growth_ratio=1.2, darton=[0.01, 0.024, 0.035, 0.046, 0.057])
    if seed is not None:
        r['seed'] = seed
    folder = os.path.join(out, 'runs', r['case'])
    os.makedirs(folder)
    json.dump(r, open(os.path.join(folder, 'result.json'), 'w'))


def test_the_summary_has_the_asked_columns_in_order(tmp_path):
    a = options(tmp_path)
    kept(a.out, 'isotropy', 1000, [None, 0.021, 0.022, 0.024, 0.026])
    kept(a.out, 'tutorial', 1000, [None, 0.02, 0.021, None, 0.03])
    kept(a.out, 'tutorial', 250, [0.01, 0.02, 0.03, 0.04, 0.05])
    cs.run(a)
    rows = list(csv.reader(open(os.path.join(a.out, 'summary.csv'))))
    assert rows[0][:len(ASKED)] == ASKED
    body = [dict(zip(rows[0], r)) for r in rows[1:]]
    # by n_p, then in the candidates' order: the tutorial first
    assert [(r['n_p'], r['candidate']) for r in body] == [
        ('250', 'tutorial'), ('1000', 'tutorial'), ('1000', 'isotropy')]
    assert body[1]['bubble_d_by_band'] == ';0.02;0.021;;0.03'
    assert body[2]['darton_by_band'] == '0.01;0.024;0.035;0.046;0.057'
    assert body[0]['bubbles_by_band'] == '0;3;5;4;2'


def test_the_chosen_set_is_its_runs_again_last(tmp_path, monkeypatch):
    """The set chosen at the end is a row of its own, 'chosen', with the
    figures of the run that measured it; the other rows stay as they are."""
    a = options(tmp_path)
    kept(a.out, 'tutorial', 1000, [None, 0.02, 0.021, None, 0.03])
    kept(a.out, 'isotropy', 1000, [None, 0.021, 0.022, 0.024, 0.026])
    monkeypatch.setattr(cs, 'CHOSEN_RUNS',
                        ('bed1-quick-similarity-np1000-isotropy',))
    cs.run(a)
    body = list(csv.DictReader(open(os.path.join(a.out, 'summary.csv'))))
    assert [r['candidate'] for r in body] == ['tutorial', 'isotropy',
                                              'chosen']
    assert body[2]['case'] == 'bed1-quick-similarity-np1000-isotropy'
    assert dict(body[2], candidate='isotropy') == body[1]


def test_every_chosen_run_is_a_kept_run_of_the_tutorial_s_set():
    runs = os.path.join(cs.ROOT, 'validation', 'report', 'coalescence',
                        'runs')
    for name in CHOSEN:
        r = json.load(open(os.path.join(runs, name, 'result.json')))
        assert r['candidate'] == 'tutorial' and r['outcome'] == 'ok', name


def test_no_kept_result_is_said(tmp_path):
    with pytest.raises(SystemExit) as e:
        cs.run(options(tmp_path))
    assert 'no result yet' in str(e.value)


@pytest.mark.parametrize('change, says', [
    (dict(window=8.0), '-statsFrom'),           # fine window before the averages
    (dict(window=0.0), '-window'),
    (dict(fine=0.5), 'at least ten'),
    (dict(np=0), '-np'),
])
def test_options_that_cannot_make_a_fine_window_are_refused(tmp_path, change,
                                                            says):
    with pytest.raises(UsageError) as e:
        cs.run(options(tmp_path, **change))
    assert says in str(e.value)


def test_a_candidate_that_fails_is_a_row_with_its_reason(tmp_path):
    a = options(tmp_path)
    kept(a.out, 'tutorial', 1000, [None, 0.02, 0.021, 0.022, 0.03])
    folder = os.path.join(a.out, 'runs', 'bed1-quick-similarity-np1000-basicAveraging')
    os.makedirs(folder)
    json.dump(dict(case='bed1-quick-similarity-np1000-basicAveraging',
                   candidate='basicAveraging', grid='28x200', n_p=1000,
                   method='similarity',
                   outcome='failed at 0.0021 s: the gas Courant number 99'),
              open(os.path.join(folder, 'result.json'), 'w'))
    cs.run(a)
    rows = list(csv.DictReader(open(os.path.join(a.out, 'summary.csv'))))
    assert [r['outcome'] for r in rows] == [
        'ok', 'failed at 0.0021 s: the gas Courant number 99']
    assert rows[1]['bubble_d_by_band'] == '' and rows[1]['p_rms'] == ''
    assert rows[1]['vp_from'] == ''      # no v_p measured


def test_seeds_name_their_runs_and_rows(tmp_path):
    """Seed 1 (the tutorials' own) keeps the name the first runs had;
    another seed is a run of its own, a row after seed 1's."""
    a = options(tmp_path, seeds=[1, 2])
    assert cs.Case(a, 'tutorial', 1).name == 'bed1-quick-similarity-np1000-tutorial'
    assert cs.Case(a, 'tutorial', 2).name == \
        'bed1-quick-similarity-np1000-tutorial-seed2'
    kept(a.out, 'tutorial', 1000, [None, 0.02, 0.021, 0.022, 0.03])
    kept(a.out, 'tutorial', 1000, [0.01, 0.02, 0.021, 0.022, 0.03], seed=2)
    cs.run(a)
    rows = list(csv.DictReader(open(os.path.join(a.out, 'summary.csv'))))
    assert [(r['candidate'], r['seed']) for r in rows] == [
        ('tutorial', '1'), ('tutorial', '2')]


def test_another_window_is_a_run_of_its_own(tmp_path):
    """The paper's 25 s with averages from 10 s is named by its window, so
    that the study's 10 s result of the same candidate is never taken for
    it; the study's own window keeps the old name."""
    a = options(tmp_path, time=25.0, statsFrom=10.0)
    assert cs.Case(a, 'tutorial', 1).name == \
        'bed1-quick-similarity-np1000-tutorial-stats10-25s'
    assert cs.Case(a, 'tutorial', 2).name == \
        'bed1-quick-similarity-np1000-tutorial-seed2-stats10-25s'
    kept(a.out, 'tutorial', 1000, [None, 0.02, 0.021, 0.022, 0.03])
    assert cs.Case(a, 'tutorial', 1).result() is None


def test_a_kept_result_of_another_window_is_refused(tmp_path):
    """-window 1 asks snapshots over 9-10 s; the kept result's are over
    8-10 s: the call stops and names the file, the kept and the asked."""
    a = options(tmp_path, window=1.0)
    kept(a.out, 'tutorial', 1000, [None, 0.02, 0.021, 0.022, 0.03])
    with pytest.raises(SystemExit) as e:
        cs.run(a)
    said = str(e.value)
    assert 'result.json' in said and '8-10' in said and '9-10' in said
    # the same call over the kept result's window reads it
    assert cs.Case(options(tmp_path), 'tutorial', 1).result()['window_s'] \
        == '8-10'


def test_height_tags_and_the_heights_of_each_bed():
    """The columns' tags: 0.3 m is '03', bed 2's 0.75 m '075' (not '08',
    which round(10 h) would give); bed 2 keeps bed 1's two heights."""
    assert [cs.height_tag(h) for h in (0.3, 0.5, 0.75)] == ['03', '05', '075']
    assert cs.HEIGHTS['2'][:2] == cs.HEIGHTS['1']
    assert {'core_vp_075', 'wall_vp_075_err'} <= set(cs.SUMMARY)


def test_the_default_n_p_is_the_tutorial_s_own(tmp_path):
    """Without -np a run has the tutorial's nParticle: 1000 on bed 1 (so
    that the kept results keep their names) and 4000 on bed 2."""
    assert (cs.tutorial_n_p('1'), cs.tutorial_n_p('2')) == (1000, 4000)
    a = options(tmp_path, bed='2', np=None)
    with pytest.raises(SystemExit):             # nothing kept yet
        cs.run(a)
    assert a.np == 4000
    assert cs.Case(a, 'tutorial', 1).name == 'bed2-quick-similarity-np4000-tutorial'
    # the paper's grid: the full variant's own n_p, as its Allrun runs it
    assert (cs.tutorial_n_p('1', 'full'), cs.tutorial_n_p('2', 'full')) == (
        100, 400)
    a = options(tmp_path, variant='full', np=None)
    with pytest.raises(SystemExit):
        cs.run(a)
    assert a.np == 100


def test_the_summary_states_each_row_s_slowest_rise():
    """A result kept before the pairs had a stride counts a cell per
    snapshot interval: bed 1 quick's 5 mm cells (1 m / 200 rows) 0.02 s
    apart, 0.25 m/s; one with a stride says its own."""
    old = dict(case='bed1-quick-similarity-np1000-tutorial', grid='28x200',
               bubbling_check=dict(snapshot_interval_s=0.02))
    row = cs.summary_row(old)
    assert row['pair_stride'] == 1 and float(row['rise_threshold_m_s']) == 0.25
    new = dict(case='bed2-quick-similarity-np4000-tutorial', grid='40x370',
               bubbling_check=dict(snapshot_interval_s=0.02, pair_stride=3,
                                   rise_threshold_m_s=0.111))
    row = cs.summary_row(new)
    assert row['pair_stride'] == 3 and row['rise_threshold_m_s'] == '0.111'
    # a run that failed has no tracking: no stride either
    assert cs.summary_row(dict(case='x', outcome='failed'))['pair_stride'] \
        is None


def test_each_wall_apart():
    """Four columns: the outer quarter on each side is one column; eight:
    two, their mean and their errors in quadrature over two."""
    from scaledmppic import runmeasures as rm
    assert rm.wall_sides([1, 2, 3, 4], [0.1, 0.2, 0.3, 0.4]) == \
        (1.0, 0.1, 4.0, 0.4)
    lv, le, rv, re_ = rm.wall_sides([1, 3, 0, 0, 0, 0, -2, -4],
                                    [0.3, 0.4, 9, 9, 9, 9, 0.6, 0.8])
    assert (lv, rv) == (2.0, -3.0)
    assert abs(le - 0.25) < 1e-12 and abs(re_ - 0.5) < 1e-12


def test_joined_candidates_are_checked_and_make_their_changes_in_order(
        tmp_path, monkeypatch):
    """alternatingColumns+isotropy is one run with both changes, in that
    order; an unknown part, the tutorial joined to a change, or a change
    named twice is refused, naming what is allowed."""
    assert cs.candidate('alternatingColumns+isotropy') == \
        'alternatingColumns+isotropy'
    for bad, said in (('alternatingColumns+foo', "'foo'"),
                      ('tutorial+isotropy', 'tutorial'),
                      ('isotropy+isotropy', 'twice')):
        with pytest.raises(argparse.ArgumentTypeError, match=said):
            cs.candidate(bad)
    made = []
    monkeypatch.setitem(cs.CANDIDATES, 'alternatingColumns',
                        lambda case: made.append(('columns', case)))
    monkeypatch.setitem(cs.CANDIDATES, 'isotropy',
                        lambda case: made.append(('isotropy', case)))
    cs.apply_candidate('isotropy+alternatingColumns', 'c')
    assert made == [('isotropy', 'c'), ('columns', 'c')]
    a = options(tmp_path)
    assert cs.Case(a, 'alternatingColumns+isotropy', 2).name == \
        'bed1-quick-similarity-np1000-alternatingColumns+isotropy-seed2'


def test_the_summary_says_what_v_p_is_from(tmp_path):
    """A result measured from the displacement flux says so; one kept
    before solidsFields wrote it was measured from the parcels' velocity."""
    a = options(tmp_path, seeds=[1, 2])
    kept(a.out, 'tutorial', 1000, [None, 0.02, 0.021, 0.022, 0.03])
    kept(a.out, 'tutorial', 1000, [0.01, 0.02, 0.021, 0.022, 0.03], seed=2)
    path = os.path.join(a.out, 'runs',
                        'bed1-quick-similarity-np1000-tutorial-seed2',
                        'result.json')
    r = json.load(open(path))
    r['solids_flux'] = 'kinematicCloud:alphasUDisplacement'
    json.dump(r, open(path, 'w'))
    cs.run(a)
    rows = list(csv.DictReader(open(os.path.join(a.out, 'summary.csv'))))
    assert [r['vp_from'] for r in rows] == ['parcelVelocity', 'displacement']


def test_a_measured_run_keeps_the_parcels_of_its_last_time_only(
        tmp_path, monkeypatch):
    """Once a run is measured and its result kept, the parcels of every
    written time but the last are removed, the fields stay (what the
    measures read, and what -remeasure reads again)."""
    a = options(tmp_path, reportOnly=False)
    case = cs.Case(a, 'tutorial')
    for t in ('0', '8', '10'):
        os.makedirs(os.path.join(case.case, t, 'lagrangian', 'kinematicCloud'))
        open(os.path.join(case.case, t, 'alpha.air'), 'w').close()
    monkeypatch.setattr(cs.Case, 'run', lambda self: None)
    monkeypatch.setattr(cs.Case, 'measure', lambda self: dict(
        case=self.name, candidate='tutorial', grid='28x200', n_p=1000,
        method='similarity', bubble_d=[None]*5, grows=None,
        growth_ratio=None))
    monkeypatch.setattr(cs, 'plot', lambda out, results: None)
    cs.run(a)
    assert os.path.exists(case.kept)
    assert [t for t in ('0', '8', '10') if os.path.isdir(
        os.path.join(case.case, t, 'lagrangian'))] == ['10']
    assert all(os.path.exists(os.path.join(case.case, t, 'alpha.air'))
               for t in ('0', '8', '10'))


def test_a_measured_run_keeps_its_snapshots_beside_its_result(
        tmp_path, monkeypatch):
    """bedProfiles' snapshots.png of the run goes to the kept folder; a
    run it cannot draw keeps its result and says why it has no picture."""
    a = options(tmp_path, reportOnly=False, seeds=[1, 2])
    monkeypatch.setattr(cs.Case, 'run', lambda self: os.makedirs(
        self.case, exist_ok=True))
    monkeypatch.setattr(cs.Case, 'measure', lambda self: dict(
        case=self.name, candidate='tutorial', grid='28x200', n_p=1000,
        method='similarity', bubble_d=[None]*5, grows=None,
        growth_ratio=None))
    monkeypatch.setattr(cs, 'plot', lambda out, results: None)

    def draw(b):
        if b.case.endswith('seed2'):
            raise SystemExit('bedProfiles: no time averages at 10')
        os.makedirs(os.path.join(b.case, 'profiles'))
        open(os.path.join(b.case, 'profiles', 'snapshots.png'), 'w').write(
            'eps_s at %d times' % b.snapshots)
    monkeypatch.setattr(cs.bedprofiles, 'run', draw)
    cs.run(a)
    one, two = cs.Case(a, 'tutorial', 1), cs.Case(a, 'tutorial', 2)
    kept = os.path.join(os.path.dirname(one.kept), 'snapshots.png')
    assert open(kept).read() == 'eps_s at 6 times'
    assert os.path.exists(two.kept)
    assert not os.path.exists(os.path.join(os.path.dirname(two.kept),
                                           'snapshots.png'))
