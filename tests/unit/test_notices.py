# -----------------------------------------------------------------------------
# Files of ours that follow OpenFOAM code keep OpenFOAM's copyright notice
# beside ours (GPL). The list grows with every such file.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))))

PARTICLE = ['Copyright (C) 2011-2017 OpenFOAM Foundation',
            'Copyright (C) 2017-2019 OpenCFD Ltd.']
DUAL = ['Copyright (C) 2013-2017 OpenFOAM Foundation']

# file -> (the OpenFOAM file it follows, the notice lines of that file)
DERIVED = {
    'src/scaledMPPIC/tracking/particleTetCache/particleTetCache.C':
        ('src/lagrangian/basic/particle/particle.C, particleI.H', PARTICLE),
    'src/scaledMPPIC/tracking/particlePatch/particle-v1912.patch':
        ('src/lagrangian/basic/particle/particle.H, particleI.H', PARTICLE),
    'src/scaledMPPIC/AveragingMethods/CachedDual/CachedDual.H':
        ('MPPIC/AveragingMethods/Dual/Dual.H', DUAL),
    'src/scaledMPPIC/AveragingMethods/CachedDual/CachedDual.C':
        ('MPPIC/AveragingMethods/Dual/Dual.C', DUAL),
    'src/scaledMPPIC/submodels/PackingModels/ScaledExplicit/ScaledExplicit.H':
        ('MPPIC/PackingModels/Explicit/Explicit.H',
         ['Copyright (C) 2013-2016 OpenFOAM Foundation']),
    'src/scaledMPPIC/submodels/PackingModels/ScaledExplicit/ScaledExplicit.C':
        ('MPPIC/PackingModels/Explicit/Explicit.C',
         ['Copyright (C) 2013-2017 OpenFOAM Foundation']),
    'applications/solvers/scaledMPPICFoam/scaledMPPICFoam.C':
        ('applications/solvers/lagrangian/DPMFoam/MPPICFoam/MPPICFoam.C',
         ['Copyright (C) 2013-2014 OpenFOAM Foundation']),
}


@pytest.mark.parametrize('path', sorted(DERIVED))
def test_derived_files_keep_openfoams_notice(path):
    origin, notice = DERIVED[path]
    text = open(os.path.join(ROOT, path)).read(4000)
    for line in notice:
        assert line in text, '%s (from %s) lacks "%s"' % (path, origin, line)
