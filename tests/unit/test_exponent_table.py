# -----------------------------------------------------------------------------
# The exponent table (exponent.csv, -exponentOf): each metric's error
# against n_p 1 by the exponent m of 1/k^m, from the study (m 0 and 1) and
# the power runs' report folders; the n_p 1 rows and the fixed-step runs
# left out, a result copied into several folders once.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import csv
import os

from scaledmppic.studies import reference

COLS = ['method', 'exponent', 'n_p', 'k', 'seeds', 'step', 'deltaT_mean',
        'metric', 'error', 'error_90', 'skill', 'correlation',
        'cpu_s_per_sim_s', 'outcome']


def summary(folder, rows):
    os.makedirs(folder)
    with open(os.path.join(folder, 'summary.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(COLS)
        for method, m, n_p, step, error in rows:
            w.writerow([method, m, n_p, '', 3, step, 6.6e-4, 'axial_eps_s',
                        error, 0.001, '', '', 10, 'ok'])


def test_errors_by_exponent_in_order_and_copies_once(tmp_path):
    study, power = str(tmp_path / 'reference'), str(tmp_path / 'exponent')
    summary(study, [('reference', '', 1, 'adaptive', 0.001),
                    ('none', '0', 27, 'adaptive', 0.026),
                    ('similarity', '1', 27, 'adaptive', 0.020),
                    ('none', '0', 27, 'fixed 0.00096', 0.024),
                    ('similarity', '1', 125, 'adaptive', 0.046)])
    # the power runs' folder holds a copy of the study's classic result
    summary(power, [('reference', '', 1, 'adaptive', 0.001),
                    ('none', '0', 27, 'adaptive', 0.026),
                    ('power-m2', '2', 27, 'adaptive', 0.030),
                    ('power-m0.5', '0.5', 27, 'adaptive', 0.022)])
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
