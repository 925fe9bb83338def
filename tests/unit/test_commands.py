# -----------------------------------------------------------------------------
# The validation commands answer -help as the README says, with a word on
# every option.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))))


def test_sweep_help_lists_every_option_with_its_meaning():
    """validation/Allrun -help (validation/runSweep): exit 0, and every
    option of the usage line has a line of help."""
    for flag in ('-help', '-h', '--help'):
        p = subprocess.run([sys.executable, os.path.join(ROOT, 'validation',
                                                         'runSweep'), flag],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                           universal_newlines=True, timeout=60)
        print(p.stdout)
        assert p.returncode == 0, p.stdout
    usage, _, body = p.stdout.partition('options:')
    options = set(re.findall(r'\[(-\w+)', usage))
    assert {'-bed', '-hours', '-reportOnly', '-np', '-out'} <= options
    for o in options - {'-help'}:
        line = re.search(r'^\s+%s\b[^\n]*\n?(\s+\S[^\n]*)?' % re.escape(o),
                         body, re.M)
        assert line and len(line.group(0).split()) > 2, o
