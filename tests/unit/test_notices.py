# -----------------------------------------------------------------------------
# Files of ours that follow OpenFOAM code keep OpenFOAM's copyright notice
# beside ours (GPL). The list grows with every such file.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))))

# file -> the OpenFOAM file it follows
DERIVED = {
    'src/scaledMPPIC/tracking/particleTetCache/particleTetCache.C':
        'src/lagrangian/basic/particle/particle.C, particleI.H',
    'src/scaledMPPIC/tracking/particlePatch/particle-v1912.patch':
        'src/lagrangian/basic/particle/particle.H, particleI.H',
}
NOTICE = ['Copyright (C) 2011-2017 OpenFOAM Foundation',
          'Copyright (C) 2017-2019 OpenCFD Ltd.']


@pytest.mark.parametrize('path', sorted(DERIVED))
def test_derived_files_keep_openfoams_notice(path):
    text = open(os.path.join(ROOT, path)).read(4000)
    for line in NOTICE:
        assert line in text, '%s (from %s) lacks "%s"' % (path, DERIVED[path],
                                                          line)
