# -----------------------------------------------------------------------------
# validation/lateralSeeding's candidates: each changes one thing of a copy of
# tutorials/referenceBed, keeps the gas flow, and stops with a message when
# the case is not the tutorial it edits.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os
import re
import shutil

import numpy as np
import pytest

from scaledmppic import ROOT
from scaledmppic.studies import lateralseeding as ls

TUTORIAL = os.path.join(ROOT, 'tutorials', 'referenceBed')


@pytest.fixture
def case(tmp_path):
    c = tmp_path / 'bed'
    shutil.copytree(TUTORIAL, c)
    return str(c)


def text(case, *path):
    return open(os.path.join(case, *path)).read()


def inlet_values(case):
    m = re.search(r'nonuniform List<vector> (\d+)\((.*?)\);',
                  text(case, '0.orig', 'U.air'))
    n = int(m.group(1))
    v = [float(x) for x in re.findall(r'\(0 ([-0-9.e]+) 0\)', m.group(2))]
    assert len(v) == n
    return np.array(v)


def test_orifices_close_two_faces_of_three_and_keep_the_flow(case):
    ls.orifices(case)
    v = inlet_values(case)
    assert len(v) == 21
    assert np.isclose(v.mean(), 1.0)             # inletVelocity 1.0
    open_ = np.flatnonzero(v > 0)
    assert list(open_) == [1, 4, 7, 10, 13, 16, 19]
    assert np.allclose(v[open_], 3.0)
    assert np.allclose(v, v[::-1])               # symmetric about the middle


def test_orifices_on_an_even_grid_keep_the_mean():
    f = ls.orifice_factors(40)
    assert np.isclose(f.mean(), 1.0)
    assert 20 in np.flatnonzero(f)               # the middle face is open
    assert set(np.diff(np.flatnonzero(f))) == {3}


def test_the_inlet_profile_keeps_the_flow_within_its_amplitude(case):
    ls.inlet_profile(case)
    v = inlet_values(case)
    assert np.isclose(v.mean(), 1.0, atol=1e-6)
    assert 0.75 < v.min() < v.max() < 1.25 and v.std() > 0.05


def test_wall_friction_changes_the_walls_only(case):
    ls.wall_friction(case)
    t = text(case, 'constant', 'cloudProperties')
    assert 'walls   { type rebound; e 0.97; mu 0.09; }' in t
    assert 'inlet   { type rebound; e 1; mu 0; }' in t


def test_isotropy_damping_adds_both_models(case):
    ls.isotropy_damping(case)
    t = text(case, 'constant', 'cloudProperties')
    assert 'isotropyModel   stochastic;' in t
    assert 'dampingModel    relaxation;' in t
    assert 'type        nonEquilibrium;' in t
    assert 'isotropyModel   none;' not in t and 'dampingModel    none;' not in t


def test_a_case_that_is_not_the_tutorial_stops_with_the_file_named(case):
    ls.isotropy(case)
    with pytest.raises(SystemExit) as e:
        ls.isotropy(case)                        # no "isotropyModel none" left
    assert 'cloudProperties' in str(e.value)
    assert 'isotropyModel   none;' in str(e.value)


def test_the_bed_candidates_set_every_variant_of_the_settings(case):
    ls.wide_bed(case)
    t = text(case, 'system', 'caseSettings')
    assert len(re.findall(r'(?m)^\s*nx\s+40;', t)) == 2   # top and quick
    assert not re.search(r'(?m)^\s*nx\s+21;', t)
    assert re.search(r'(?m)^width\s+0.2;', t)
    ls.fast_gas(case)
    assert re.search(r'(?m)^inletVelocity\s+1.5;',
                     text(case, 'system', 'caseSettings'))
    with pytest.raises(SystemExit) as e:
        ls.set_settings(case, noSuchKey=1)
    assert 'noSuchKey' in str(e.value) and 'caseSettings' in str(e.value)
