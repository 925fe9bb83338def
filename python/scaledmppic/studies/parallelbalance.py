# -----------------------------------------------------------------------------
# scaledmppic.studies.parallelbalance: what validation/parallelBalance does
# (its header lists the options).
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import json
import os
import shutil
import tempfile

import numpy as np

from .. import foamio
from .. import foamcase as fc
from ..commands import UsageError


def rank_shares(ranks, weights, nranks):
    """Each rank's share of the weights (per cell) of one field."""
    return np.bincount(ranks, weights=weights, minlength=nranks)/weights.sum()


def profile_weights(result, y):
    """The time-averaged solids of a kept result.json's axial profile at the
    cell centres' heights y (the profile is laterally averaged)."""
    with open(result) as f:
        r = json.load(f)
    return np.interp(y, np.array(r['z']), np.array(r['axial']))


def decompose(case, load_height, nranks):
    """The cell-to-rank list of decomposePar (the case's decomposeParDict,
    numberOfSubdomains nranks) on packedBed's weights, without or with
    loadHeight (m)."""
    pbd = 'system/packedBedDict'
    if load_height is None:
        fc.run(['foamDictionary', '-entry', 'loadHeight', '-remove', pbd],
               cwd=case, check=False)
    else:
        fc.foam_set(case, pbd, 'loadHeight', load_height)
    fc.foam_set(case, 'system/decomposeParDict', 'numberOfSubdomains', nranks)
    for cmd in (['packedBed'], ['decomposePar', '-cellDist', '-force']):
        rc, out = fc.run(cmd, cwd=case, check=False, log='log.' + cmd[0])
        if rc != 0:     # e.g. a loadHeight below the static bed
            error = out[out.find('FOAM FATAL'):].strip().splitlines()
            raise UsageError('%s failed%s: %s' % (
                cmd[0], '' if load_height is None
                else ' with loadHeight %g' % load_height,
                ' '.join(error[1:3]) if error else out[-300:]))
    return np.array(foamio.read_internal(
        os.path.join(case, '0', 'cellDist'))).astype(int)


def run(a):
    """validation/parallelBalance: what the command does with its options a."""
    case = os.path.abspath(a.case)
    for need in ('constant/polyMesh', 'system/packedBedDict',
                 'system/decomposeParDict'):
        if not os.path.exists(os.path.join(case, need)):
            raise UsageError('-case %s: no %s (a meshed bed case)' % (a.case, need))
    if a.ranks < 2:
        raise UsageError('-ranks needs 2 or more')
    if a.profile and not os.path.isfile(a.profile):
        raise UsageError('-profile %s: no such file (a kept result.json)'
                         % a.profile)
    heights = [None] + list(a.loadHeight)
    work = tempfile.mkdtemp(prefix='parallelBalance-')
    try:
        copy = os.path.join(work, 'case')
        os.makedirs(copy)
        for d in ('constant', 'system'):
            shutil.copytree(os.path.join(case, d), os.path.join(copy, d),
                            ignore=shutil.ignore_patterns('processor*'))
        zero = '0.orig' if os.path.isdir(os.path.join(case, '0.orig')) else '0'
        shutil.copytree(os.path.join(case, zero), os.path.join(copy, '0'),
                        ignore=shutil.ignore_patterns('lagrangian'))
        for func in ('writeCellCentres', 'writeCellVolumes'):
            fc.run(['postProcess', '-func', func, '-time', '0'], cwd=copy,
                   log='log.' + func)
        y = np.array(foamio.read_internal(os.path.join(copy, '0', 'Cy')))
        if a.profile:
            fields = [profile_weights(a.profile, y)]
            what = 'the time-averaged axial profile of %s' % a.profile
        else:
            times = foamio.time_dirs(case, a.t0, a.t1)
            times = [t for t in times if os.path.exists(os.path.join(
                case, t, 'kinematicCloud:alphas'))]
            if not times:
                raise UsageError('-case %s: no kinematicCloud:alphas snapshot '
                                 'in [%g, %g] s (or give -profile)'
                                 % (a.case, a.t0, a.t1))
            fields = [np.array(foamio.read_internal(os.path.join(
                case, t, 'kinematicCloud:alphas'))) for t in times]
            what = ('%d snapshot%s of kinematicCloud:alphas, %s-%s s'
                    % (len(times), '' if len(times) == 1 else 's', times[0],
                       times[-1]))
        # the parcels of a cell: its solids fraction times its volume
        vol = np.array(foamio.read_internal(os.path.join(copy, '0', 'V')))
        print('parallelBalance: %s, %d ranks, the parcels by %s'
              % (a.case, a.ranks, what))
        print('%-22s %12s %12s %12s' % ('weights', 'heaviest', 'its max',
                                        'cells max'))
        for h in heights:
            ranks = decompose(copy, h, a.ranks)
            heavy = np.array([rank_shares(ranks, f*vol, a.ranks).max()
                              for f in fields])
            cells = np.bincount(ranks, minlength=a.ranks).max()/len(ranks)
            label = ('packed bed' if h is None else 'loadHeight %g m' % h)
            print('%-22s %12.3f %12.3f %12.3f' % (label, heavy.mean(),
                                                  heavy.max(), cells))
        print('(heaviest: the heaviest rank\'s share of the parcels, its mean '
              'over the snapshots and its largest; even is %.3f)'
              % (1.0/a.ranks))
    finally:
        shutil.rmtree(work, ignore_errors=True)
