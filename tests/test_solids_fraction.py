# -----------------------------------------------------------------------------
# The solids volume fraction the gas sees (constant/cloudProperties
# solution/solidsFraction): "dual" deposits each parcel through the dual
# mesh (src/scaledMPPIC/AveragingMethods/dualDeposition), "evenDual" the
# same with each cell's volume split evenly among its points. They must hold the
# parcels' volume exactly, in serial and across processors, and remove the
# step-to-step pressure jitter that the cell sum ("cell", OpenFOAM's) gives
# when one parcel fills a large part of its cell.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import math
import os

import pytest

import casefixtures as fc

CP = 'constant/cloudProperties'


def solids_volumes(case):
    """(solids volume of the gas's alpha, parcel volume, smallest alpha) at
    the latest time."""
    t = fc.latest_time(case)
    V = fc.read_internal(os.path.join(case, '0', 'V'))
    alpha = fc.read_internal(os.path.join(case, t, 'alpha.air'), len(V))
    _, mass = fc.cloud_mass(os.path.join(case, t))
    rho = fc.read_cloud_field(os.path.join(case, t, 'lagrangian',
                                           'kinematicCloud', 'rho'))[0]
    return (math.fsum((1 - a)*v for a, v in zip(alpha, V)), mass/rho,
            min(alpha))


@pytest.mark.parametrize('ranks', [1, 2])
def test_dual_deposition_holds_the_parcel_volume(tmp_path, ranks):
    cases = {}
    # cells 10 mm, a step of 1e-3 s (the tutorials' cell size per step):
    # at 2e-4 s the stressGradient continuation is 25 times stiffer and its
    # kicks gathered 0.9 of solids in single cells of the cell method
    for method in ('dual', 'evenDual', 'cell'):
        case = fc.make_bed(str(tmp_path/method), end_time=0.01, delta_t=1e-3,
                           cloud={'solution/solidsFraction': method})
        fc.run(['postProcess', '-func', 'writeCellVolumes', '-time', '0'],
               cwd=case, log='log.writeCellVolumes')
        cases[method] = fc.run_solver(case, ranks)
    for method, case in cases.items():
        gas, parcels, amin = solids_volumes(case)
        print('%s, %d rank(s): solids volume %.12g m3 in alpha.air, %.12g m3 '
              'of parcels, smallest alpha.air %.3f'
              % (method, ranks, gas, parcels, amin))
        # alphac is bounded by 1 - alphaMax: no cell may reach it here
        assert amin > 0.15
        assert abs(gas - parcels) < 1e-9*parcels
    # the methods give different fields: each path is the one run
    t = fc.latest_time(cases['dual'])
    for a, b in (('dual', 'cell'), ('evenDual', 'dual')):
        diff = fc.max_rel_diff(
            fc.read_internal(os.path.join(cases[a], t, 'alpha.air')),
            fc.read_internal(os.path.join(cases[b], t, 'alpha.air')))
        assert diff > 1e-3, (a, b, diff)


def pressure_jitter(case):
    """rms of the step-to-step change of the inlet pressure over the second
    half of the run, relative to its mean."""
    d = os.path.join(case, 'postProcessing', 'inletPressure')
    path = os.path.join(d, os.listdir(d)[0], 'surfaceFieldValue.dat')
    rows = [tuple(map(float, l.split()[:2])) for l in open(path)
            if l.strip() and not l.startswith('#')]
    half = rows[len(rows)//2:]
    p = [x for _, x in half]
    steps = [b - a for a, b in zip(p, p[1:])]
    return math.sqrt(math.fsum(s*s for s in steps)/len(steps))/(
        math.fsum(p)/len(p))


def test_dual_deposition_removes_the_pressure_jitter(tmp_path):
    """n_p 8000 on 10 mm cells, 2 mm deep: one parcel fills 0.14 of its cell
    (bed 1 quick at n_p 2000 has the same fill). The cell sum moves that
    much volume from cell to cell in one step when a parcel crosses a face;
    the gas must follow, and the inlet pressure jumps from step to step."""
    jitter = {}
    for method in ('cell', 'dual'):
        case = fc.make_bed(str(tmp_path/method), end_time=0.04, n_particle=8000,
                           cloud={'solution/solidsFraction': method})
        fc.run(['scaledMPPICFoam'], cwd=case, log='log.scaledMPPICFoam')
        jitter[method] = pressure_jitter(case)
        print('%s: step-to-step inlet pressure change rms %.2f%% of the mean'
              % (method, 100*jitter[method]))
    assert jitter['dual'] < 0.1*jitter['cell']


@pytest.mark.quick
def test_unknown_solids_fraction_is_rejected(tmp_path):
    case = fc.make_bed(str(tmp_path/'bad'), end_time=0.0004,
                       cloud={'solution/solidsFraction': 'smooth'})
    rc, log = fc.run(['scaledMPPICFoam'], cwd=case, check=False)
    assert rc != 0
    assert 'FOAM FATAL IO ERROR' in log
    assert 'Unknown solidsFraction smooth' in log
    assert 'cell' in log and 'dual' in log
    assert 'kinematicCloudProperties' in log    # the dictionary's file
