# -----------------------------------------------------------------------------
# scaledmppic.case: small bed cases made from the tutorials, runs of OpenFOAM
# commands, and comparisons of their results (the tests and benchmarks).
# Standard library only. License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import math
import os
import re
import shutil
import subprocess
import time

from . import ROOT
from .foamio import (read_internal, read_cloud_field, read_positions,  # noqa
                     flat, max_rel_diff, time_dirs, read_dat, read_verdict)

TUTORIALS = os.path.join(ROOT, 'tutorials')


class RunError(AssertionError):
    pass


def run(cmd, cwd, log=None, check=True, env=None, timeout=900):
    """Run a command in a case; write its output to log; return (rc, text)."""
    e = dict(os.environ)
    if env:
        e.update(env)
    p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, env=e, timeout=timeout,
                       universal_newlines=True)
    if log:
        with open(os.path.join(cwd, log), 'w') as f:
            f.write(p.stdout)
    if check and p.returncode != 0:
        raise RunError('%s failed (exit %d) in %s:\n%s'
                       % (' '.join(cmd), p.returncode, cwd, p.stdout[-3000:]))
    return p.returncode, p.stdout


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


def foam_set(case, dict_path, entry, value):
    run(['foamDictionary', '-entry', entry, '-set', str(value), dict_path],
        cwd=case)


def add_function(case, name, type_name, entries='',
                 lib='libscaledMPPICFunctionObjects.so'):
    """Add a function object (by default one of ours, from lib) to the
    functions of system/controlDict, first among them."""
    path = os.path.join(case, 'system', 'controlDict')
    text = open(path).read()
    body = ('%s { type %s; libs ("%s"); %s }'
            % (name, type_name, lib, entries))
    m = re.search(r'^functions\s*\{', text, re.M)
    if m:
        text = text[:m.end()] + '\n    ' + body + '\n' + text[m.end():]
    else:
        text += '\nfunctions\n{\n    %s\n}\n' % body
    open(path, 'w').write(text)


def add_time_info(case):
    """OpenFOAM's timeInfo function object (the CPU and clock time of every
    step, postProcessing/timeInfo): what the cost figures read."""
    add_function(case, 'timeInfo', 'timeInfo',
                 'writeControl timeStep; writeInterval 1;',
                 lib='libutilityFunctionObjects.so')


def foam_remove(case, dict_path, entry):
    run(['foamDictionary', '-entry', entry, '-remove', dict_path], cwd=case)


def make_bed(dest, tutorial='bubblingBed1', nx=14, ny=40, height=0.4,
             bed_height=0.2, alpha_s=0.55, n_particle=2000, d=0.00019,
             end_time=0.02, write_interval=None, delta_t=2e-4, settings=None,
             cloud=None, ascii=True):
    """A small bed case from a tutorial, meshed and with its initial parcels.

    The step is fixed at delta_t (settings={'adjustTimeStep': 'yes'}: the
    adaptive step, delta_t the first step);
    settings: extra {entry: value} for system/caseSettings;
    cloud: {entry: value} for constant/cloudProperties (foamDictionary paths).
    """
    shutil.copytree(os.path.join(TUTORIALS, tutorial), dest)
    shutil.copytree(os.path.join(dest, '0.orig'), os.path.join(dest, '0'))
    s = dict(nx=nx, ny=ny, height=height, endTime=end_time, deltaT=delta_t,
             writeInterval=write_interval or end_time, adjustTimeStep='no')
    s.update(settings or {})
    for k, v in s.items():
        foam_set(dest, 'system/caseSettings', k, v)
    if ascii:
        foam_set(dest, 'system/controlDict', 'writeFormat', 'ascii')
        foam_set(dest, 'system/controlDict', 'writePrecision', 17)
    c = {'subModels/injectionModels/initialBed/nParticle': n_particle,
         'subModels/injectionModels/initialBed/sizeDistribution/'
         'fixedValueDistribution/value': d}
    c.update(cloud or {})
    for k, v in c.items():
        foam_set(dest, 'constant/cloudProperties', k, v)
    foam_set(dest, 'system/packedBedDict', 'bedHeight', bed_height)
    foam_set(dest, 'system/packedBedDict', 'alphaS', alpha_s)
    run(['blockMesh'], cwd=dest, log='log.blockMesh')
    run(['packedBed'], cwd=dest, log='log.packedBed')
    return dest


def run_solver(case, ranks=1):
    """scaledMPPICFoam on a case: serially, or decomposePar, mpirun -np
    ranks -parallel and reconstructPar of the latest time."""
    if ranks == 1:
        run(['scaledMPPICFoam'], cwd=case, log='log.scaledMPPICFoam')
        return case
    run(['decomposePar'], cwd=case, log='log.decomposePar')
    run(['mpirun', '-np', str(ranks), 'scaledMPPICFoam', '-parallel'],
        cwd=case, log='log.scaledMPPICFoam')
    run(['reconstructPar', '-latestTime'], cwd=case, log='log.reconstructPar')
    return case


def latest_time(case):
    return time_dirs(case)[-1]


def cloud_mass(time_dir, cloud='kinematicCloud'):
    """Parcel count and solid mass sum(nParticle rho pi/6 d^3) of a time."""
    lag = os.path.join(time_dir, 'lagrangian', cloud)
    npc = read_cloud_field(os.path.join(lag, 'nParticle'))
    d = read_cloud_field(os.path.join(lag, 'd'))
    rho = read_cloud_field(os.path.join(lag, 'rho'))
    mass = math.fsum(n*r*math.pi/6*x**3 for n, r, x in zip(npc, rho, d))
    return len(npc), mass


ERGUN_WEN_YU = '''        ErgunWenYuDrag
        {
            alphac      alpha.air;
        }
'''


def set_drag(case, text):
    """Replace the tutorial's drag entry of particleForces by text."""
    path = os.path.join(case, 'constant', 'cloudProperties')
    s = open(path).read()
    i = s.index('particleForces')
    j = re.compile(r'gravity\s*;').search(s, i).start()
    k = s.index('{', i)
    s = s[:k + 1] + '\n' + text + '        ' + s[j:]
    open(path, 'w').write(s)


def stock_compatible(case):
    """Only what the stock MPPICFoam also has: Ergun/Wen-Yu drag, dual
    averaging, the cell-sum solids fraction, the explicit packing model, no
    solidsFields, no function objects."""
    set_drag(case, ERGUN_WEN_YU)
    cp = 'constant/cloudProperties'
    foam_set(case, cp, 'solution/averagingMethod', 'dual')
    foam_set(case, cp, 'solution/solidsFraction', 'cell')
    foam_set(case, cp, 'subModels/packingModel', 'explicit')
    foam_remove(case, cp, 'cloudFunctions/solidsFields')
    foam_remove(case, 'system/controlDict', 'functions')


def emms_drag(hd_text, exponent=None):
    """The text of an EMMSBubbling entry with an HdModel dictionary body."""
    e = '' if exponent is None else '            WenYuExponent %s;\n' % exponent
    return ('        EMMSBubbling\n        {\n            alphac alpha.air;\n'
            + e + '            HdModel\n            {\n' + hd_text
            + '\n            }\n        }\n')
