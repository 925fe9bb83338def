# -----------------------------------------------------------------------------
# validation/Allrun end to end on a reduced sweep (bed 1 quick, two n_p, one
# method, 0.4 s with averages over the last 0.2 s; the stability grid for
# 0.1 s), into a temporary folder: every chart and table and the report;
# then an interrupted sweep resumes without repeating completed runs.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import csv
import json
import os
import shutil

import foamcase as fc

ALLRUN = os.path.join(fc.ROOT, 'validation', 'Allrun')
ARGS = ['-bed', '1', '-np', '2000', '4000', '-models', 'similarity',
        '-time', '0.4', '-statsFrom', '0.2', '-sample', '0.05',
        '-stabilityTime', '0.1']


def test_reduced_sweep_and_resume(tmp_path):
    runs, out = str(tmp_path/'runs'), str(tmp_path/'report')
    args = ARGS + ['-runs', runs, '-out', out]
    _, log = fc.run([ALLRUN] + args, cwd=str(tmp_path), log='log.sweep',
                    timeout=900)
    print(log[-3000:])
    for f in ('report.md', 'runs.csv', 'stability.csv', 'stability.png',
              'bed1-quick-profiles.png', 'bed1-quick-deviation.png',
              'bed1-quick-deviation.csv', 'bed1-quick-speed-accuracy.png'):
        assert os.path.getsize(os.path.join(out, f)) > 100, f
    rows = list(csv.DictReader(open(os.path.join(out, 'runs.csv'))))
    assert sorted((r['grid'], int(r['n_p'])) for r in rows) == [
        ('28x200', 2000), ('28x200', 4000), ('56x400', 2000), ('56x400', 4000)]
    sweep_rows = [r for r in rows if r['grid'] == '28x200']
    assert all(r['outcome'] == 'ok' for r in sweep_rows)
    assert [int(r['parcels']) for r in sweep_rows] == [10720, 5360]
    for r in rows:
        assert r['outcome'] in ('ok', 'failed', 'crashed')
        assert float(r['solver_wall_s']) >= 0
    report = open(os.path.join(out, 'report.md')).read()
    for words in ('## Bed 1, quick grid 28x200', 'noise floor',
                  '## Stability map', '### Reading', 'mean axial sigma'):
        assert words in report, words
    # the deviation in the report is Eq. 44 of the two runs' profiles
    d = os.path.join(runs, 'bed1-quick-28x200')
    r1 = json.load(open(os.path.join(d, 'similarity-np2000', 'result.json')))
    r2 = json.load(open(os.path.join(d, 'similarity-np4000', 'result.json')))
    inside = [i for i, (a, b) in enumerate(zip(r1['axial'], r2['axial']))
              if a > 0.02 or b > 0.02]
    mean = sum(abs(r2['axial'][i] - r1['axial'][i]) for i in inside)/len(inside)
    assert '| 4000 | 5360 | ok |' in report and ('%.4f' % mean) in report

    # interrupted: one run lost its result and its last time (cut off after
    # writing 0.35 s); the others are not repeated
    cut = os.path.join(d, 'similarity-np4000')
    os.remove(os.path.join(cut, 'result.json'))
    shutil.rmtree(os.path.join(cut, '0.4'))
    stamps = {p: os.path.getmtime(os.path.join(p, 'result.json'))
              for p in (os.path.join(d, 'similarity-np2000'),)}
    _, log = fc.run([ALLRUN] + args, cwd=str(tmp_path), log='log.resume',
                    timeout=900)
    print(log[-2000:])
    assert '3 done before, 1 to run' in log and '(continued)' in log
    for p, t in stamps.items():
        assert os.path.getmtime(os.path.join(p, 'result.json')) == t
    solver_log = open(os.path.join(cut, 'log.scaledMPPICFoam')).read()
    part = solver_log.split('// sweep: continued')[-1]
    first = part[part.index('\nTime = '):].split('\n')[1]
    print('continued run starts at', first)
    assert first.startswith('Time = 0.35')
    res = json.load(open(os.path.join(cut, 'result.json')))
    assert res['outcome'] == 'ok' and res['resumed']
