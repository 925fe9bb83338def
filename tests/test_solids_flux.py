# -----------------------------------------------------------------------------
# The solids flux of the cloud function object solidsFields: its
# kinematicCloud:alphasUDisplacement is the parcels' moves over the step, so
# that summed over the cells it is exactly how far the solids' centre moved
# in that step. With OpenFOAM's explicit packing model the end-of-step
# velocity (kinematicCloud:alphasU) is not: it carries the packing
# correction, which is why the profiles' v_p is taken from the displacements.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import math
import os

import pytest

import casefixtures as fc
from scaledmppic import modelsets as ms

DT = 1e-3


def solids_moment(time_dir):
    """sum(n_p V_p y_p) over the parcels of a written time (m^4)."""
    lag = os.path.join(time_dir, 'lagrangian', 'kinematicCloud')
    n = fc.read_cloud_field(os.path.join(lag, 'nParticle'))
    d = fc.read_cloud_field(os.path.join(lag, 'd'))
    pos = fc.read_positions(os.path.join(lag, 'positions'))
    return math.fsum(k*math.pi/6*x**3*p[1] for k, x, p in zip(n, d, pos))


def flux_sum(case, t, field):
    """sum over the cells of the field's y component times the cell volume
    (m^4/s)."""
    V = fc.read_internal(os.path.join(case, '0', 'V'))
    f = fc.read_internal(os.path.join(case, t, 'kinematicCloud:' + field),
                         len(V))
    return math.fsum(u[1]*v for u, v in zip(f, V))


@pytest.mark.quick
@pytest.mark.parametrize('ranks', [1, 2])
def test_displacement_flux_is_how_far_the_solids_moved(tmp_path, ranks):
    # 20 steps of a 1 cm bed with the explicit packing model, every step
    # written (a settling bed: its solids' centre moves every step)
    case = fc.make_bed(str(tmp_path/'bed'), end_time=20*DT,
                       write_interval=DT, delta_t=DT)
    ms.explicit_isotropy(case)
    fc.run(['postProcess', '-func', 'writeCellVolumes', '-time', '0'],
           cwd=case, log='log.writeCellVolumes')
    fc.run_solver(case, ranks, all_times=True)
    times = fc.time_dirs(case)[-6:]
    for a, b in zip(times[:-1], times[1:]):
        moved = (solids_moment(os.path.join(case, b))
                 - solids_moment(os.path.join(case, a)))
        displaced = flux_sum(case, b, 'alphasUDisplacement')*DT
        velocity = flux_sum(case, b, 'alphasU')*DT
        print('%s-%s s: the solids moved %.6e m^4; displacement flux %.6e, '
              'parcel-velocity flux %.6e' % (a, b, moved, displaced, velocity))
        assert abs(moved) > 1e-12        # the bed does move
        assert abs(displaced - moved) < 1e-6*abs(moved)
        # the end-of-step velocity does not say how far they moved
        assert abs(velocity - moved) > 0.01*abs(moved)
