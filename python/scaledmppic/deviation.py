# -----------------------------------------------------------------------------
# scaledMPPICFoam: the deviation of an n_p sweep's profiles (paper Eq. 44,
# with the square the text lost) and the deviation that statistical noise
# alone would give.
#
#     sigma(z) = sqrt( sum_i (x_i(z) - x_1(z))^2 / (n - 1) )
#
# x_1 is the profile of the smallest n_p of the sweep, n the number of n_p
# values (the i = 1 term is zero). If each profile x_i is a time average
# with standard error s_i(z) (for example bedstats.noise, from the halves of
# its window), the expected square of x_i - x_1 from noise alone is
# s_i^2 + s_1^2, so the noise floor of sigma is
#
#     sigma_0(z) = sqrt( sum_{i>1} (s_i(z)^2 + s_1(z)^2) / (n - 1) )
#
# and a deviation above its floor is more than chance. Needs numpy.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import numpy as np


def sigma(profiles):
    """Eq. 44 at each point: profiles is a sequence of n >= 2 equal-length
    profiles, the reference (smallest n_p) first."""
    x = np.asarray(profiles, dtype=float)
    if x.ndim != 2 or len(x) < 2:
        raise ValueError('the deviation needs at least two profiles of the '
                         'same length, the reference first')
    return np.sqrt(np.sum((x[1:] - x[0])**2, axis=0)/(len(x) - 1))


def noise_floor(noises):
    """The sigma that the profiles' standard errors alone give (same order
    as the profiles)."""
    s = np.asarray(noises, dtype=float)
    if s.ndim != 2 or len(s) < 2:
        raise ValueError('the noise floor needs the noise of at least two '
                         'profiles, the reference first')
    return np.sqrt(np.sum(s[1:]**2 + s[0]**2, axis=0)/(len(s) - 1))


def mean_over(values, mask=None):
    """The mean of a deviation profile over the points where mask holds
    (all points if no mask)."""
    v = np.asarray(values, dtype=float)
    if mask is not None:
        v = v[np.asarray(mask, dtype=bool)]
    if not len(v):
        raise ValueError('no points to average the deviation over')
    return float(v.mean())


def bed_mask(profiles, threshold=0.02):
    """The points inside the bed: where any profile exceeds threshold
    (axial eps_s profiles: the freeboard's zeros would dilute the mean)."""
    return np.any(np.asarray(profiles, dtype=float) > threshold, axis=0)
