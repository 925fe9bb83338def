# -----------------------------------------------------------------------------
# The reference study (validation/Allrun -bed reference): at n_p = 1 the
# classic and the scaled method are one model (identical fields), and a
# reduced study end to end on a small copy of tutorials/referenceBed: its
# summary, its errors recomputed by hand from the kept results, and a
# continued study with an empty runs folder (a fresh machine) that skips
# every kept run.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import csv
import json
import os
import shutil

import numpy as np
import pytest

import casefixtures as fc
from scaledmppic.foamio import read_internal, read_cloud_field, max_rel_diff

ALLRUN = os.path.join(fc.ROOT, 'validation', 'Allrun')
SMALL = dict(width=0.03, height=0.1, nx=6, ny=20, bedHeight=0.03,
             profileHeight=0.015)


def small_bed(dest, n_p, model, end_time=0.02):
    """The reference bed's physics on 6 x 20 cells (13 800 particles)."""
    fc.make_bed(dest, tutorial='referenceBed', nx=SMALL['nx'],
                ny=SMALL['ny'], height=SMALL['height'],
                bed_height=SMALL['bedHeight'], n_particle=n_p, d=0.0007,
                end_time=end_time, delta_t=5e-4,
                settings={'width': SMALL['width']},
                cloud={'subModels/scalingModel': model})
    return fc.run_solver(dest)


def fields(case):
    t = os.path.join(case, fc.latest_time(case))
    out = {f: read_internal(os.path.join(t, f))
           for f in ('alpha.air', 'U.air', 'p')}
    out['parcel U'] = read_cloud_field(os.path.join(
        t, 'lagrangian', 'kinematicCloud', 'U'))
    return out


@pytest.mark.quick
def test_np1_is_one_model_for_both_methods(tmp_path):
    """At n_p 1 (k = 1) none and similarity give the same fields to the
    last digit; at n_p 27 (k = 3) they differ (the comparison can fail)."""
    diffs = {}
    for n_p in (1, 27):
        a = fields(small_bed(str(tmp_path/('none%d' % n_p)), n_p, 'none'))
        b = fields(small_bed(str(tmp_path/('similarity%d' % n_p)), n_p,
                             'similarity'))
        diffs[n_p] = {f: max_rel_diff(a[f], b[f]) for f in a}
    print(diffs)
    assert all(d == 0.0 for d in diffs[1].values()), diffs[1]
    assert max(diffs[27].values()) > 1e-6, diffs[27]


def small_reference_case(dest):
    shutil.copytree(os.path.join(fc.TUTORIALS, 'referenceBed'), dest)
    for key in ('width', 'height', 'profileHeight'):
        fc.foam_set(dest, 'system/caseSettings', key, SMALL[key])
    fc.foam_set(dest, 'system/caseSettings', 'quick/nx', SMALL['nx'])
    fc.foam_set(dest, 'system/caseSettings', 'quick/ny', SMALL['ny'])
    fc.foam_set(dest, 'system/packedBedDict', 'bedHeight', SMALL['bedHeight'])
    return dest


def test_reduced_reference_study_and_continue_elsewhere(tmp_path):
    bed = small_reference_case(str(tmp_path/'smallBed'))
    out = str(tmp_path/'report')
    args = [ALLRUN, '-bed', 'reference', '-case', bed, '-np', '1', '27',
            '-seeds', '1', '2', '-time', '0.4', '-statsFrom', '0.1',
            '-sample', '0.05', '-out', out]
    _, log = fc.run(args + ['-runs', str(tmp_path/'runs')], cwd=str(tmp_path),
                    log='log.study', timeout=900)
    print(log[-2000:])
    rows = {(r['method'], int(r['n_p'])): r for r in
            csv.DictReader(open(os.path.join(out, 'summary-wide.csv')))}
    # the long form: a row per method, n_p and metric
    long = list(csv.DictReader(open(os.path.join(out, 'summary.csv'))))
    assert set(long[0]) >= {'method', 'exponent', 'n_p', 'k', 'seeds',
                            'deltaT_mean', 'metric', 'error', 'error_90',
                            'skill', 'cpu_s_per_sim_s', 'outcome'}
    got = {(r['method'], r['metric']) for r in long if r['n_p'] == '27'}
    methods = ('none', 'similarity')
    base = {(m, k) for m in methods
            for k in ('axial_eps_s', 'lateral_eps_s', 'lateral_vp',
                      'bed_height', 'pressure_rms', 'pressure_frequency')}
    # the tracked bubbles: a rate always (0 where none rises), a diameter
    # and a rise velocity only where n_p 1 and the run have bubbles
    bubbles = {(m, k) for m in methods
               for k in ('bubble_diameter', 'rise_velocity')}
    rates = {(m, 'bubbles_per_second') for m in methods}
    assert base | rates <= got <= base | rates | bubbles, got
    assert os.path.exists(os.path.join(out, 'closer.csv'))
    assert set(rows) == {('reference', 1), ('none', 27), ('similarity', 27)}
    for key in ('method', 'n_p', 'k', 'seeds', 'error_axial',
                'error_axial_spread', 'error_lateral_eps', 'error_lateral_vp',
                'error_height', 'wall_s_per_sim_s', 'deltaT',
                'max_mean_eps_s', 'outcome'):
        assert key in rows[('none', 27)], key
    assert rows[('reference', 1)]['seeds'] == '2'
    for r in rows.values():
        assert r['outcome'] == 'ok', r

    # the errors by hand from the kept results
    kept = os.path.join(out, 'runs', 'reference-quick-6x20')

    def load(name):
        return json.load(open(os.path.join(kept, name, 'result.json')))
    refs = [load('none-np1-seed1'), load('none-np1-seed2')]
    ref = np.mean([r['axial'] for r in refs], axis=0)
    mask = ref > 0.02
    for model in ('none', 'similarity'):
        # every n_p is seeded: the mean of its seeds' errors, and their
        # standard deviation
        runs = [load('%s-np27-seed%d' % (model, s)) for s in (1, 2)]
        e = [np.sqrt(np.mean((np.array(r['axial']) - ref)[mask]**2))
             for r in runs]
        row = rows[(model, 27)]
        assert row['seeds'] == '2'
        assert abs(float(row['error_axial']) - np.mean(e)) < 1e-5*max(e)
        sd = abs(e[0] - e[1])/np.sqrt(2)
        assert abs(float(row['error_axial_spread']) - sd) < 1e-9 + 1e-5*sd
        h = np.mean([abs(r['bed_height'] - np.mean([q['bed_height']
                                                     for q in refs]))
                     for r in runs])
        assert abs(float(row['error_height']) - h) < 1e-9 + 1e-5*h
    # the floor: each seed against the other
    f = np.sqrt(np.mean((np.array(refs[0]['axial'])
                         - np.array(refs[1]['axial']))[mask]**2))
    assert abs(float(rows[('reference', 1)]['error_axial']) - f) < 1e-5*max(f, 1e-9)
    for png in ('reference-speed-accuracy.png', 'reference-errors.png',
                'reference-profiles.png'):
        with open(os.path.join(out, png), 'rb') as p:
            assert p.read(8) == b'\x89PNG\r\n\x1a\n', png
    report = open(os.path.join(out, 'report.md')).read()
    assert 'n_p 27 (k 3.0): axial error classic' in report
    # a completed run keeps its parcels at its last time only
    # (a -case copy's raw runs: in a folder named by the copy)
    raw = str(tmp_path/'runs'/'case-smallBed'/'reference-quick-6x20'/
              'none-np1-seed1')
    with_parcels = [t for t in fc.time_dirs(raw)
                    if os.path.isdir(os.path.join(raw, t, 'lagrangian'))]
    assert with_parcels == [fc.time_dirs(raw)[-1]], with_parcels

    # a fresh machine: no raw runs, the kept results - nothing runs again
    _, log = fc.run(args + ['-runs', str(tmp_path/'elsewhere')],
                    cwd=str(tmp_path), log='log.continued', timeout=300)
    assert '6 done before, 0 to run' in log, log[-2000:]
    assert not os.path.exists(str(tmp_path/'elsewhere'/'case-smallBed'/
                                  'reference-quick-6x20'))
