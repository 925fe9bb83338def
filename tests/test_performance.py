# -----------------------------------------------------------------------------
# Performance work must not change results: the cached dual averaging equals
# OpenFOAM's dual averaging, in serial and on 2 METIS ranks. (Speed is
# measured by validation/benchmark, not asserted here.)
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import shutil

import pytest

import foamcase as fc
from test_foundation import compare_runs


@pytest.mark.parametrize('ranks', [1, 2])
def test_dualCached_equals_dual(tmp_path, ranks):
    cached = fc.make_bed(str(tmp_path/'cached'), end_time=0.03,
                         cloud={'subModels/scalingModel': 'similarity',
                                'solution/averagingMethod': 'dualCached'})
    dual = str(tmp_path/'dual')
    shutil.copytree(cached, dual)
    fc.foam_set(dual, 'constant/cloudProperties', 'solution/averagingMethod', 'dual')
    for case in (cached, dual):
        fc.run_solver(case, ranks)
    t = fc.latest_time(cached)
    assert t == fc.latest_time(dual) and float(t) > 0
    log = open(tmp_path/'cached'/'log.scaledMPPICFoam').read()
    assert 'dualCached' in open(tmp_path/'cached'/'constant'/'cloudProperties').read()
    assert 'FOAM FATAL' not in log
    diffs = compare_runs(cached, dual, t)
    print('%d rank(s): largest difference dualCached/dual %.3g'
          % (ranks, max(diffs.values())))
    assert max(diffs.values()) == 0, diffs


def _profiling():
    import os
    import sys
    sys.path.insert(0, os.path.join(os.path.dirname(os.path.dirname(
        os.path.abspath(__file__))), 'validation'))
    import profiling
    return profiling


def test_profile_phases_of_synthetic_stacks():
    """validation/profileBreakdown's attribution: the first phase (in the
    order of profiling.PHASES) that any frame of a stack belongs to."""
    P = _profiling()
    cloud = 'Foam::MPPICCloud<Foam::KinematicCloud<X> >::motion'
    text = '\n'.join([
        # malloc inside the dual averaging's constructor: averaging
        '  98970 malloc', '  a958b operator new',
        '  7937 Foam::AveragingMethods::Dual<double>::Dual', '  1 ' + cloud, '',
        # the drag inside a parcel's move: drag, not tracking
        '  1 Foam::ParticleForceList<X>::calcCoupled',
        '  2 Foam::KinematicParcel<Foam::particle>::move<X>', '  3 ' + cloud, '',
        # a tet walk: tracking
        '  1 Foam::particle::trackToStationaryTri', '  2 Foam::particle::trackToFace',
        '  3 [unknown]', '',
        # the pressure solver: gas solve
        '  1 Foam::GaussSeidelSmoother::smooth', '  2 Foam::GAMGSolver::solve',
        '  3 Foam::fvMatrix<double>::solveSegregated', '  4 [unknown]', '',
        # locating parcels at injection: start-up, even though it tracks
        '  1 Foam::particle::trackToFace', '  2 Foam::particle::locate',
        '  3 Foam::ManualInjection<X>::setPositionAndCell', '',
        # the explicit packing correction
        '  1 Foam::PackingModels::Explicit<X>::velocityCorrection', '  2 ' + cloud, '',
        # only unnamed frames of the stripped stock binary: unresolved
        '  1 [unknown]', '  2 [unknown]', '',
        # a free outside any phase: other, and counted as allocation
        '  1 cfree@GLIBC_2.2.5', '  2 Foam::List<double>::~List', ''])
    stacks = P.parse_perf_script(text)
    got = [P.classify(s) for s in stacks]
    assert got == ['averaging', 'drag and forces', 'tracking', 'gas solve',
                   'start-up and output', 'packing', 'unresolved', 'other']
    counts, alloc = P.breakdown(stacks)
    assert sum(counts.values()) == 8
    assert counts['tracking'] == 1 and counts['unresolved'] == 1
    # malloc (averaging) and free (other): both in the time loop
    assert alloc == 2
    assert not P.is_allocation(['Foam::mallocWrapper'])
