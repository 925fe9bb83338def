# -----------------------------------------------------------------------------
# validation/wallLean (scaledmppic.studies.walllean): a lean to one wall
# found in every seed is flagged, leans of either sign are not, a symmetric
# profile has none, and right means the high-x wall.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import argparse
import csv
import json
import os

import numpy as np
import pytest

from scaledmppic.studies import walllean as wl

X = (np.arange(20) + 0.5)/20


def profile(lean_vp, lean_eps=0.0, err=0.001, height=0.04):
    """A core-annulus profile (symmetric) plus a linear lean across the
    width: lean_vp is the right quarter's mean minus the left's."""
    sym = 0.01*np.cos(2*np.pi*X)
    ramp = (X - 0.5)/0.75          # quarter means at -+0.5, so R - L = 1
    return dict(height=height, eps=list(0.4 + lean_eps*ramp),
                eps_error=[err]*20, vp=list(sym + lean_vp*ramp),
                vp_error=[err]*20)


def report(tmp_path, leans, model='similarity', n_p=64):
    for seed, lean in enumerate(leans, 1):
        d = tmp_path/'rep'/'runs'/'reference-quick-20x50'/(
            '%s-np%d-seed%d' % (model, n_p, seed))
        os.makedirs(d)
        json.dump(dict(model=model, n_p=n_p, seed=seed, outcome='ok',
                       lateral=[profile(lean, lean_eps=-lean)]),
                  open(d/'result.json', 'w'))
    return str(tmp_path/'rep')


def test_right_minus_left_and_a_symmetric_profile():
    lean = wl.run_leans(dict(lateral=[profile(0.01), profile(0.0)]))
    assert lean[0]['d_vp'] == pytest.approx(0.01)
    # five columns a side, each error 0.001: 0.001/sqrt(5) a side
    assert lean[0]['d_vp_err'] == pytest.approx(np.hypot(0.001, 0.001)/5**0.5)
    assert abs(lean[1]['d_vp']) < 1e-12 and abs(lean[1]['d_eps']) < 1e-12


def test_a_lean_in_every_seed_is_one_way(tmp_path):
    g = wl.groups(wl.read(report(tmp_path, [-0.015, -0.012, -0.018])))
    assert len(g) == 1 and g[0]['seeds'] == 3 and g[0]['one_way']
    assert g[0]['vp_same_way'] == 3 and g[0]['d_vp'] == pytest.approx(-0.015)


@pytest.mark.parametrize('leans', [[-0.015, 0.012, -0.018],   # either sign
                                   [-0.015, -0.0002, -0.018],  # one in noise
                                   [-0.015]])                  # one seed
def test_leans_that_are_not_one_way(tmp_path, leans):
    g = wl.groups(wl.read(report(tmp_path, leans)))
    assert not g[0]['one_way']


def test_the_command_writes_its_tables(tmp_path):
    rep = report(tmp_path, [0.01, 0.012])
    a = argparse.Namespace(of=[rep], out=str(tmp_path/'out'))
    wl.run(a)
    rows = list(csv.DictReader(open(tmp_path/'out'/'summary.csv')))
    assert rows[0]['one_way'] == 'True' and rows[0]['seeds'] == '2'
    assert len(list(csv.DictReader(open(tmp_path/'out'/'runs.csv')))) == 2
    with pytest.raises(SystemExit, match='no kept result'):
        wl.run(argparse.Namespace(of=[str(tmp_path/'empty')],
                                  out=str(tmp_path/'out')))


def test_against_n_p_1_as_measured_and_without_the_lean(tmp_path):
    """A run that is n_p 1's profile plus a lean differs from it as
    measured and not at all once both are made symmetric; a report without
    n_p 1 has no such table."""
    rep = report(tmp_path, [-0.015, -0.015], n_p=64)
    assert wl.against_np1(rep) == []
    d = tmp_path/'rep'/'runs'/'reference-quick-20x50'/'none-np1-seed1'
    os.makedirs(d)
    json.dump(dict(model='none', n_p=1, seed=1, outcome='ok',
                   lateral=[profile(0.0)]), open(d/'result.json', 'w'))
    (row,) = wl.against_np1(rep)
    assert (row['model'], row['n_p'], row['seeds']) == ('similarity', 64, 2)
    ramp = (X - 0.5)/0.75
    assert row['vp_error'] == pytest.approx(0.015*np.sqrt(np.mean(ramp**2)))
    assert row['vp_error_symmetric'] < 1e-12
    assert row['vp_correlation_symmetric'] == pytest.approx(1.0)
    assert row['vp_correlation'] < 1.0
    assert wl.symmetric([1.0, 2.0, 5.0]).tolist() == [3.0, 2.0, 3.0]
