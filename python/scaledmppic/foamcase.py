# -----------------------------------------------------------------------------
# scaledmppic.foamcase: OpenFOAM cases made from the tutorials and edited
# (foamDictionary, function objects), and OpenFOAM commands run in them: what
# the studies and benchmarks build their cases with.
# Standard library only. License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os
import re
import shutil
import subprocess

from . import ROOT
from . import columnmesh
from .foamio import time_dirs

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
    block_mesh(dest)
    run(['packedBed'], cwd=dest, log='log.packedBed')
    return dest


MESH_BLOCKS = ('single', 'alternatingColumns')


def mesh_blocks(case):
    """The case's caseSettings meshBlocks: single (system/blockMeshDict, also
    where caseSettings does not say) or alternatingColumns."""
    settings = os.path.join(case, 'system', 'caseSettings')
    text = open(settings).read() if os.path.exists(settings) else ''
    m = re.search(r'^meshBlocks\s+(\w+)\s*;', text, re.M)
    if m and m.group(1) not in MESH_BLOCKS:
        raise RunError('%s: meshBlocks %s: allowed %s'
                       % (settings, m.group(1), ' or '.join(MESH_BLOCKS)))
    return m.group(1) if m else 'single'


def mesh_tag(blocks):
    """A mesh's blocks (mesh_blocks) in a run's name: '' for one block (the
    names runs had before the meshes were named), '-alternatingColumns'
    otherwise, so that runs of the same cells on other blocks never share a
    folder or a kept result."""
    return '' if blocks == 'single' else '-' + blocks


def block_mesh(case):
    """Mesh the case as its Allrun does: blockMesh on system/blockMeshDict,
    or with caseSettings' meshBlocks alternatingColumns on the blocks
    scaledmppic.columnmesh writes for its grid."""
    if mesh_blocks(case) == 'alternatingColumns':
        run(['blockMesh', '-dict', os.path.relpath(columnmesh.write(case),
                                                   case)],
            cwd=case, log='log.blockMesh')
    else:
        run(['blockMesh'], cwd=case, log='log.blockMesh')


def latest_time(case):
    return time_dirs(case)[-1]


def decomposed_ranks(case):
    """How many processor folders the case has (0: not decomposed)."""
    return sum(1 for d in os.listdir(case)
               if re.fullmatch(r'processor\d+', d)) if os.path.isdir(case) else 0


def has_run(case):
    """Whether the case has written a time after 0 (a run to continue),
    its own or, decomposed, its first processor's (a parallel run stopped
    before it was reconstructed)."""
    if not os.path.isdir(case):
        return False
    folders = [case] + ([os.path.join(case, 'processor0')]
                        if decomposed_ranks(case) else [])
    return any(float(t) > 0 for d in folders for t in time_dirs(d))


def copy_changed(source, case, change=None):
    """A fresh copy of the case source at case (an earlier one removed),
    edited by change(case) when given, with OpenFOAM's timeInfo added (its
    CPU time is the studies' cost)."""
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(source, case)
    if change:
        change(case)
    add_time_info(case)


def allrun(case, options):
    """The case's Allrun with options (a list), its output to log.Allrun;
    returns the exit code."""
    with open(os.path.join(case, 'log.Allrun'), 'w') as log:
        return subprocess.run(['./Allrun'] + options, cwd=case, stdout=log,
                              stderr=subprocess.STDOUT).returncode


def continue_to(case, end, write_interval=None):
    """Continue the case's solver from its last written time to end (and
    from then on write every write_interval s, when given); a decomposed
    case on its processors (mpirun, one rank each), its new times then
    reconstructed. Returns (exit code, the log's name); (0, None) when the
    case has reached end."""
    ranks = decomposed_ranks(case)
    last = float(latest_time(case))
    name = None
    if last < end - 1e-9:
        # the solver starts from the processors' own latest time, which a
        # parallel run stopped before its reconstruction has beyond last
        foam_set(case, 'system/caseSettings', 'endTime', end)
        if write_interval:
            foam_set(case, 'system/caseSettings', 'writeInterval',
                     write_interval)
        name = 'log.scaledMPPICFoam-from-%g' % last
        cmd = (['mpirun', '-np', str(ranks), 'scaledMPPICFoam', '-parallel']
               if ranks > 1 else ['scaledMPPICFoam'])
        with open(os.path.join(case, name), 'w') as log:
            rc = subprocess.run(cmd, cwd=case, stdout=log,
                                stderr=subprocess.STDOUT).returncode
        if rc:
            return rc, name
    if ranks > 1:
        with open(os.path.join(case, 'log.reconstructPar-newTimes'), 'a') as log:
            rc = subprocess.run(['reconstructPar', '-newTimes'], cwd=case,
                                stdout=log, stderr=subprocess.STDOUT).returncode
        if rc:
            return rc, 'log.reconstructPar-newTimes'
    return 0, name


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
