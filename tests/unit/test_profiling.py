# -----------------------------------------------------------------------------
# The attribution of perf samples to the solver's phases (scaledmppic.profiling,
# used by validation/profileBreakdown), on synthetic stacks.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
from scaledmppic import profiling


def test_profile_phases_of_synthetic_stacks():
    """validation/profileBreakdown's attribution (scaledmppic.profiling): the first phase (in the
    order of profiling.PHASES) that any frame of a stack belongs to."""
    P = profiling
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
