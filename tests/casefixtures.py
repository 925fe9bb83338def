# -----------------------------------------------------------------------------
# The tests' case helpers: scaledmppic.foamcase (cases from the tutorials,
# foamDictionary edits, commands run in a case) and the readers of
# scaledmppic.foamio under one name, with what only the tests use: runs that
# are signalled, serial and parallel solver runs, the cloud's mass, and the
# EMMS drag entry. License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import math
import os
import subprocess
import time

from scaledmppic.foamcase import *  # noqa: F401,F403
from scaledmppic.foamcase import run
from scaledmppic.foamio import (read_internal, read_cloud_field,  # noqa: F401
                                read_positions, flat, max_rel_diff, time_dirs,
                                read_dat, read_verdict)


def signal_when(cmd, cwd, log, ready, sig, timeout=600, end_timeout=300):
    """Start cmd in cwd (output to log), send it sig once ready() is true
    (waiting up to timeout s), and return its exit code (waiting up to
    end_timeout s); fails if cmd ended before the signal."""
    with open(log, 'w') as f:
        p = subprocess.Popen(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT)
        try:
            deadline = time.time() + timeout
            while p.poll() is None and time.time() < deadline and not ready():
                time.sleep(0.05)
            assert p.poll() is None, '%s ended before the signal' % cmd[0]
            p.send_signal(sig)
            return p.wait(timeout=end_timeout)
        finally:
            if p.poll() is None:
                p.kill()


def run_solver(case, ranks=1, all_times=False):
    """scaledMPPICFoam on a case: serially, or decomposePar, mpirun -np
    ranks -parallel and reconstructPar of the latest time (all_times: of
    every written time)."""
    if ranks == 1:
        run(['scaledMPPICFoam'], cwd=case, log='log.scaledMPPICFoam')
        return case
    run(['decomposePar'], cwd=case, log='log.decomposePar')
    run(['mpirun', '-np', str(ranks), 'scaledMPPICFoam', '-parallel'],
        cwd=case, log='log.scaledMPPICFoam')
    run(['reconstructPar'] + ([] if all_times else ['-latestTime']), cwd=case,
        log='log.reconstructPar')
    return case


def cloud_mass(time_dir, cloud='kinematicCloud'):
    """Parcel count and solid mass sum(nParticle rho pi/6 d^3) of a time."""
    lag = os.path.join(time_dir, 'lagrangian', cloud)
    npc = read_cloud_field(os.path.join(lag, 'nParticle'))
    d = read_cloud_field(os.path.join(lag, 'd'))
    rho = read_cloud_field(os.path.join(lag, 'rho'))
    mass = math.fsum(n*r*math.pi/6*x**3 for n, r, x in zip(npc, rho, d))
    return len(npc), mass


def emms_drag(hd_text, exponent=None):
    """The text of an EMMSBubbling entry with an HdModel dictionary body."""
    e = '' if exponent is None else '            WenYuExponent %s;\n' % exponent
    return ('        EMMSBubbling\n        {\n            alphac alpha.air;\n'
            + e + '            HdModel\n            {\n' + hd_text
            + '\n            }\n        }\n')
