# -----------------------------------------------------------------------------
# scaledmppic.modelsets: the changes of a tutorial case that the bed-physics
# studies compare (validation/lateralSeeding, validation/coalescenceStudy):
# each edits a copy of a tutorial in place and stops, naming the file, when
# the case is not the tutorial it was written for.
# numpy. License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os
import re
import sys

import numpy as np

from .foamio import case_setting

# OpenFOAM's Goldschmidt tutorial (MPPICFoam): its isotropy model
ISOTROPY = '''    isotropyModel   stochastic;
    stochasticCoeffs
    {
        timeScaleModel
        {
            type        isotropic;
            alphaPacked 0.65;
            e           0.9;
        }
    }'''


# OpenFOAM's injectionChannel tutorial (MPPICFoam): its damping model
DAMPING = '''    dampingModel    relaxation;
    relaxationCoeffs
    {
        timeScaleModel
        {
            type        nonEquilibrium;
            alphaPacked 0.58;
            e           0.9;
        }
    }'''


def replace_once(path, old, new):
    """path's text with old replaced by new (exit naming both when old is
    not there: the case is not the tutorial this candidate edits)."""
    text = open(path).read()
    if old not in text:
        sys.exit('no "%s" in %s: not the tutorial case this change '
                 'edits' % (old.strip(), path))
    open(path, 'w').write(text.replace(old, new, 1))


def cloud_properties(case):
    return os.path.join(case, 'constant', 'cloudProperties')


def isotropy(case):
    replace_once(cloud_properties(case),
                 '    isotropyModel   none;', ISOTROPY)


def isotropy_damping(case):
    isotropy(case)
    replace_once(cloud_properties(case),
                 '    dampingModel    none;', DAMPING)


def set_walls(case, e, mu):
    """The walls' rebound (restitution e, friction mu) in
    constant/cloudProperties (ValueError naming the file if it has no walls
    entry of the localInteraction)."""
    path = cloud_properties(case)
    text = open(path).read()
    new, n = re.subn(r'(\bwalls\s*\{\s*type\s+rebound;\s*)e\s+[^;]+;\s*mu\s+'
                     r'[^;]+;', r'\g<1>e %g; mu %g;' % (e, mu), text)
    if n != 1:
        raise ValueError('%s: no "walls { type rebound; e ..; mu ..; }" '
                         'entry' % path)
    open(path, 'w').write(new)


def wall_friction(case, e=0.97, mu=0.09):
    """The side walls' rebound of OpenFOAM's Goldschmidt and cyclone
    tutorials (e 0.97, mu 0.09) instead of the elastic, frictionless one."""
    set_walls(case, e, mu)


def packed_bed_seed(case, seed):
    """The packed bed's random seed (system/packedBedDict): another draw of
    the initial parcel positions."""
    path = os.path.join(case, 'system', 'packedBedDict')
    text, n = re.subn(r'(?m)^(seed\s+)\d+;', r'\g<1>%d;' % seed,
                      open(path).read())
    if n != 1:
        sys.exit('no "seed N;" in %s: not a packedBed case' % path)
    open(path, 'w').write(text)


def set_inlet(case, factors):
    """Each inlet face's velocity: the tutorial's mean times its factor
    (the factors' mean is 1, so the gas flow is the tutorial's)."""
    path = os.path.join(case, '0.orig', 'U.air')
    u = case_setting(case, 'inletVelocity')
    values = ' '.join('(0 %.6f 0)' % (u*x) for x in factors)
    replace_once(path, 'value           uniform (0 $inletVelocity 0);',
                 'value           nonuniform List<vector> %d(%s);'
                 % (len(factors), values))


def inlet_profile(case, amplitude=0.2, seed=1):
    n = int(case_setting(case, 'nx'))
    f = 1 + amplitude*np.random.default_rng(seed).uniform(-1, 1, n)
    set_inlet(case, f/f.mean())


def orifice_factors(n, pitch=3):
    """A perforated plate on the grid: every pitch-th face, from the
    middle face outwards, carries the gas at pitch times the mean, the
    faces between are closed. Symmetric about the middle when n is odd."""
    middle = n//2
    f = np.array([float(abs(i - middle) % pitch == 0) for i in range(n)])
    return f/f.mean()


def orifices(case):
    set_inlet(case, orifice_factors(int(case_setting(case, 'nx'))))


def set_settings(case, **values):
    """Every line "key value;" of system/caseSettings (the top level and
    the variants) set to the new value (exit naming the key when absent)."""
    path = os.path.join(case, 'system', 'caseSettings')
    text = open(path).read()
    for key, value in values.items():
        text, n = re.subn(r'(?m)^(\s*%s\s+)[^;\s]+;' % key,
                          lambda m: '%s%s;' % (m.group(1), value), text)
        if n == 0:
            sys.exit('no "%s" in %s' % (key, path))
    open(path, 'w').write(text)


def fast_gas(case):
    """The inlet at 1.5 m/s: 3.0 U_mf (U_mf 0.49 m/s) instead of 2.0."""
    set_settings(case, inletVelocity=1.5)


def wide_bed(case):
    """The bed 0.2 m wide (40 cells of 5 mm) instead of 0.105 m (21), at
    the same static height 0.06 m: 184 000 particles, aspect 0.3
    instead of 0.57."""
    set_settings(case, width=0.2, nx=40)


def cell_solids(case):
    """The solids fraction the gas sees by OpenFOAM's cell deposition (each
    parcel's volume in the cell holding it) instead of the dual mesh's."""
    replace_once(cloud_properties(case), '    solidsFraction  dual;',
                 '    solidsFraction  cell;')


def basic_averaging(case):
    """OpenFOAM's basic averaging of the MPPIC models (cell values,
    interpolated cell-point) instead of the dual one (a smoothing kernel
    about two cells wide)."""
    replace_once(cloud_properties(case), '    averagingMethod dualCached;',
                 '    averagingMethod basic;')


def set_every(path, key, value, old=None):
    """Every entry "key old;" of path (old None: any number) at value; exit
    naming the entry and the file when there is none (the case is not the
    tutorial the change edits)."""
    number = r'[-+.0-9eE]+' if old is None else re.escape(old)
    text, n = re.subn(r'(?m)^(\s*%s\s+)%s;' % (key, number),
                      r'\g<1>%g;' % value, open(path).read())
    if n == 0:
        sys.exit('no "%s" entry in %s: not the tutorial case this change '
                 'edits' % (key if old is None else '%s %s;' % (key, old),
                            path))
    open(path, 'w').write(text)


def two_phase_hd(case):
    """The sub-grid drag: the EMMS/bubbling drag's H_d by the two-phase
    theory, the table of the tutorial's constant/HdTwoPhase (bin/HdTwoPhase),
    instead of H_d 1."""
    if not os.path.isfile(os.path.join(case, 'constant', 'HdTwoPhase')):
        sys.exit('no constant/HdTwoPhase in %s: write it with bin/HdTwoPhase'
                 % case)
    replace_once(cloud_properties(case),
                 'type            constant;\n                value           1;',
                 '#include "HdTwoPhase"')


def alpha_packed(case, value=0.65):
    """Every particle stress's alphaPacked at value (Goldschmidt's 0.65;
    the tutorials: 0.6)."""
    set_every(cloud_properties(case), 'alphaPacked', value, old='0.6')


def solid_stress(case, **values):
    """Every particle stress's constants of p_s = pSolid eps_s^beta /
    (alphaPacked - eps_s) set to values (pSolid, beta; the tutorials': 10,
    2)."""
    for key, value in values.items():
        if key not in ('pSolid', 'beta'):
            raise ValueError('solid_stress sets pSolid or beta, not %s' % key)
        set_every(cloud_properties(case), key, value)


def drag_exponent(case, value=2.65):
    """The EMMS/bubbling drag's Wen-Yu voidage exponent at value
    (OpenFOAM's WenYu: 2.65; the tutorials, as the paper: 2.7)."""
    replace_once(cloud_properties(case), 'WenYuExponent   2.7;',
                 'WenYuExponent   %g;' % value)


def explicit_isotropy(case):
    """OpenFOAM's own MPPIC sub-models as its Goldschmidt tutorial uses
    them: the explicit packing model (its alphaPacked 0.65, times 1/k^m as
    every packing model here) with the stochastic isotropy model."""
    alpha_packed(case)
    replace_once(cloud_properties(case), '    packingModel    stressGradient;',
                 '    packingModel    explicit;')
    isotropy(case)


# the tutorials' block, and the same block turned half a turn about the
# vertical (x -> width - x, z -> depth - z): the same cells in space, but
# numbered from the other wall, their faces' points in the other order
BLOCK_VERTICES = """    (0      0       0)
    ($width 0       0)
    ($width $height 0)
    (0      $height 0)
    (0      0       $depth)
    ($width 0       $depth)
    ($width $height $depth)
    (0      $height $depth)"""
TURNED_VERTICES = """    ($width 0       $depth)
    (0      0       $depth)
    (0      $height $depth)
    ($width $height $depth)
    ($width 0       0)
    (0      0       0)
    (0      $height 0)
    ($width $height 0)"""


def mirrored_mesh(case):
    """The mesh built from the other wall: the block turned half a turn
    about the vertical, so that a bias that follows the mesh's numbering
    or its faces' orientation changes sides and one of the physics does
    not."""
    replace_once(os.path.join(case, 'system', 'blockMeshDict'),
                 BLOCK_VERTICES, TURNED_VERTICES)


def even_dual_solids(case):
    """The solids fraction the gas sees by the dual deposition with even
    shares (solidsFraction evenDual: each cell's volume split equally among
    its points) instead of the tetrahedra's volumes (dual)."""
    replace_once(cloud_properties(case), '    solidsFraction  dual;',
                 '    solidsFraction  evenDual;')


def alternating_columns(case):
    """The tutorial's mesh as one block per column of cells, every second
    block turned half a turn about the vertical (as mirroredMesh turns the
    whole mesh): a bias that follows the mesh's orientation points one way
    in one column and the other way in the next. caseSettings' meshBlocks
    alternatingColumns: Allrun writes the blocks for the variant's grid
    (scaledmppic.columnmesh)."""
    replace_once(os.path.join(case, 'system', 'caseSettings'),
                 'meshBlocks      single;', 'meshBlocks      alternatingColumns;')


def cell_gas_velocity(case):
    """The gas velocity at a parcel from its cell (interpolation cell)
    instead of the tet-wise linear cellPoint: the drag then sees no
    interpolation whose tets are oriented by the mesh."""
    replace_once(cloud_properties(case), '        U.air           cellPoint;',
                 '        U.air           cell;')


def wide_fast_bed(case):
    """wideBed and fastGas together: the bed 0.2 m wide at 3.0 U_mf."""
    wide_bed(case)
    fast_gas(case)
