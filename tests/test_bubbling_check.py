# -----------------------------------------------------------------------------
# validation/bubblingCheck on a run that was continued: the inlet pressure
# of every run part is read (a restart writes its function objects' tables
# into a folder of its own), not only the first part's; and the check
# states the slowest rise it counts (a cell per pair of snapshots, a stride
# of intervals apart).
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import json
import os

import casefixtures as fc

CHECK = os.path.join(fc.ROOT, 'validation', 'bubblingCheck')


def test_continued_run_reads_every_part(tmp_path):
    case = fc.make_bed(str(tmp_path/'bed'), end_time=0.15, write_interval=0.05,
                       delta_t=5e-4, settings={'statsStart': 0},
                       cloud={'subModels/scalingModel': 'none'})
    fc.run(['scaledMPPICFoam'], cwd=case, log='log.part1', timeout=600)
    fc.foam_set(case, 'system/controlDict', 'endTime', 0.3)
    fc.run(['scaledMPPICFoam'], cwd=case, log='log.part2', timeout=600)
    parts = sorted(os.listdir(os.path.join(case, 'postProcessing',
                                           'inletPressure')), key=float)
    assert parts == ['0', '0.15'], parts
    # the cell centres the check maps the fields with (Allrun writes them)
    fc.run(['postProcess', '-func', 'writeCellCentres', '-time', '0'],
           cwd=case, log='log.writeCellCentres')
    out = str(tmp_path/'bubbling.json')
    rc, log = fc.run([CHECK, '-case', case, '-json', out], cwd=str(tmp_path),
                     check=False)
    print(log[-1500:])
    # 0: bubbles, 1: none; a Python error also exits 1
    assert rc in (0, 1) and 'Traceback' not in log, 'bubblingCheck failed'
    res = json.load(open(out))
    # 0.05 s windows over 0-0.3 s: both parts (the first alone gives 2)
    assert res['pressure_windows'] >= 5, res['pressure_windows']
    assert abs(res['to_s'] - 0.3) < 1e-9
    # the slowest rise counted: a cell (0.4 m / 40 rows) per pair. A pair of
    # consecutive snapshots (0.2 m/s) would be faster than 0.25 sqrt(g D) of
    # the smallest bubble (D = sqrt(36/pi) cells = 3.385 cm: 0.144 m/s), so
    # a pair spans two intervals: 0.1 m/s
    assert res['pair_stride'] == 2, res['pair_stride']
    assert abs(res['rise_threshold_m_s'] - 0.01/0.1) < 1e-9
