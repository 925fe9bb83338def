# -----------------------------------------------------------------------------
# The inlet pressure's spectral peak (scaledmppic.runmeasures.peak_power_share,
# used by validation/lateralSeeding): a periodic regime puts most of the power
# into one peak, broadband fluctuations do not.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import numpy as np

from scaledmppic import runmeasures as rm


def test_a_periodic_signal_has_its_power_in_the_peak():
    t = np.arange(0, 2, 7e-4)                    # adaptive-like steps
    rng = np.random.default_rng(3)
    p = 80*np.sin(2*np.pi*5.56*t) + 5*rng.standard_normal(len(t))
    f0, share = rm.peak_power_share(t, p, 0.0, 2.0)
    print(f0, share)
    assert abs(f0 - 5.56) < 0.25
    assert share > 0.8


def test_broadband_fluctuations_are_not_a_peak():
    """Red noise (an AR(1) process, as bubbles give) over 2 s: no single
    peak holds much of the power."""
    rng = np.random.default_rng(4)
    dt = 1e-3
    n = 2000
    p = np.zeros(n)
    for i in range(1, n):
        p[i] = 0.97*p[i - 1] + rng.standard_normal()
    t = np.arange(n)*dt
    f0, share = rm.peak_power_share(t, p, 0.0, 2.0)
    print(f0, share)
    assert share < 0.4
