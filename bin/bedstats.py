# -----------------------------------------------------------------------------
# scaledMPPICFoam: time-averaged axial eps_s profile of a bed case from its
# written snapshots, with the statistical noise of that average.
#
# The mean over the snapshots in a window [t0, t1] is compared with the
# means of its two halves: if the halves were independent samples of the
# same statistics, each would scatter about the full mean by about half
# their difference, so
#     noise(z) = |mean_first_half(z) - mean_second_half(z)| / 2
# estimates the standard error of the full mean at height z, and a profile
# difference larger than the noise of both profiles is more than chance.
# Used by validation/timeStepStudy; needs numpy (Debian's python3).
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os

import numpy as np

from foamio import read_internal, grid_indices, case_setting, time_dirs


class AxialProfiles:
    """Width-averaged eps_s = 1 - alpha.air per grid row of a structured
    nx x ny bed case (cell rows from 0/C, written by writeCellCentres)."""

    def __init__(self, case):
        self.case = case
        C = read_internal(os.path.join(case, '0', 'C'))
        self.nx = int(case_setting(case, 'nx'))
        self.ny = int(case_setting(case, 'ny'))
        height = case_setting(case, 'height')
        _, iy = grid_indices(C, 0, 0, case_setting(case, 'width'), height,
                             self.nx, self.ny)
        self.rows = np.array(iy)
        self.z = (np.arange(self.ny) + 0.5)*height/self.ny

    def snapshot(self, t):
        alpha = np.array(read_internal(os.path.join(self.case, t, 'alpha.air'),
                                       len(self.rows)))
        sums = np.bincount(self.rows, weights=1 - alpha, minlength=self.ny)
        return sums/self.nx

    def window(self, t0, t1, times=None):
        """(mean, noise, snapshots) over the snapshots in [t0, t1] (or over
        the given time folders)."""
        tt = times if times is not None else \
            [t for t in time_dirs(self.case, t0, t1) if float(t) > 0]
        if len(tt) < 4:
            raise ValueError('%s: %d snapshots in [%g, %g] s; at least 4 are '
                             'needed' % (self.case, len(tt), t0, t1))
        p = np.array([self.snapshot(t) for t in tt])
        h = len(p)//2
        return p.mean(axis=0), noise(p[:h], p[h:2*h]), len(tt)


def noise(first, second):
    """Half the difference of the means of the two halves of a window."""
    return np.abs(np.mean(first, axis=0) - np.mean(second, axis=0))/2


def rms(x):
    return float(np.sqrt(np.mean(np.square(x))))
