# scaledMPPICFoam tests: shared fixtures. License: GPL-3.0-or-later
import os
import sys

import pytest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))


@pytest.fixture(autouse=True, scope='session')
def _openfoam_environment():
    if not os.environ.get('WM_PROJECT_DIR') or not os.environ.get('FOAM_USER_APPBIN'):
        pytest.exit('no OpenFOAM environment: run the tests through ./Alltest', 2)
