# -----------------------------------------------------------------------------
# The deviation of an n_p sweep (paper Eq. 44) and its noise floor
# (validation/deviation.py), against values computed by hand.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import math
import os
import sys

import pytest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))), 'validation'))
import deviation as dv  # noqa: E402

# three n_p, the reference (smallest n_p) first, at three heights
PROFILES = [[0.50, 0.40, 0.00],
            [0.60, 0.40, 0.10],
            [0.30, 0.50, 0.00]]


def test_sigma_by_hand():
    # z0: (0.1^2 + 0.2^2)/2 = 0.025; z1: (0 + 0.1^2)/2; z2: (0.1^2 + 0)/2
    expect = [math.sqrt(0.025), math.sqrt(0.005), math.sqrt(0.005)]
    got = dv.sigma(PROFILES)
    assert got == pytest.approx(expect, abs=1e-15)
    assert dv.mean_over(got) == pytest.approx(sum(expect)/3, abs=1e-15)
    # the bed: points where any profile exceeds 0.02 (all three here);
    # without the third point's 0.1 it would be left out
    assert list(dv.bed_mask(PROFILES)) == [True, True, True]
    assert list(dv.bed_mask([[0.5, 0.0], [0.4, 0.01]])) == [True, False]
    assert dv.mean_over(got, [True, True, False]) == pytest.approx(
        (expect[0] + expect[1])/2, abs=1e-15)


def test_two_profiles_is_their_difference():
    # n = 2: sigma = |x_2 - x_1|
    assert dv.sigma([[0.1, 0.5], [0.4, 0.2]]) == pytest.approx([0.3, 0.3])


def test_noise_floor_by_hand():
    # s_1 = 0.01, s_2 = 0.02, s_3 = 0.03 at one point:
    # ((0.02^2 + 0.01^2) + (0.03^2 + 0.01^2))/2 = (0.0005 + 0.0010)/2
    got = dv.noise_floor([[0.01], [0.02], [0.03]])
    assert got == pytest.approx([math.sqrt(0.00075)], abs=1e-15)


def test_noise_floor_is_what_noise_gives():
    # profiles that differ only by noise of known standard error deviate,
    # on average over many points, by the floor
    import numpy as np
    rng = np.random.default_rng(3)
    s = np.array([0.01, 0.02, 0.04])[:, None]*np.ones((3, 20000))
    x = 0.5 + s*rng.standard_normal(s.shape)
    ratio = np.sqrt(np.mean(dv.sigma(x)**2))/np.sqrt(np.mean(dv.noise_floor(s)**2))
    assert ratio == pytest.approx(1, abs=0.02)


def test_bad_input():
    with pytest.raises(ValueError):
        dv.sigma([[0.1, 0.2]])
    with pytest.raises(ValueError):
        dv.noise_floor([[0.1]])
    with pytest.raises(ValueError):
        dv.mean_over([0.1, 0.2], [False, False])
