# -----------------------------------------------------------------------------
# The reference study's step-convergence table (timestep.csv, -timestepOf):
# each method's errors at every step side by side, a result copied into
# several report folders listed once, the n_p 1 rows left out.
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
        for method, n_p, step, dt, error in rows:
            w.writerow([method, '', n_p, '', 3, step, dt, 'axial_eps_s', error,
                        0.001, '', '', 10, 'ok'])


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
        assert len(list(csv.DictReader(f))) == 3
