# -----------------------------------------------------------------------------
# scaledmppic.columnmesh: a bed's blockMeshDict as one block per column of
# cells, every second block turned half a turn about the vertical
# (caseSettings' meshBlocks alternatingColumns; bin/alternatingColumnsMesh).
#
# Why: OpenFOAM tracks and interpolates in tetrahedra made from a base point
# of each face (its first on these meshes) and one diagonal of the face. On
# a mesh of one block every face has its diagonal the same way round, and a bubbling bed's mean circulation takes
# that handedness (doc/physics.md section 3). Turning every second column
# turns the diagonals with it, so that the lean points one way in one
# column and the other way in the next, and cancels across the bed.
# Standard library only. License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import os

from .foamio import case_setting

HEADER = """/*--------------------------------*- C++ -*----------------------------------*\\
| scaledMPPICFoam: written by alternatingColumnsMesh from caseSettings        |
\\*---------------------------------------------------------------------------*/
FoamFile
{
    version     2.0;
    format      ascii;
    class       dictionary;
    location    "system";
    object      blockMeshDict;
}
// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

// One block per column of cells (%d x %d cells over %g m x %g m, %g m deep),
// every second block turned half a turn about the vertical, so that the
// faces' diagonals alternate from column to column (doc/physics.md section
// 3). Edit system/caseSettings and run alternatingColumnsMesh again, not
// this file: Allrun does both when meshBlocks is alternatingColumns.

scale   1;

"""

# the boundary as the single-block tutorials name it
PATCH_TYPES = (('inlet', 'patch'), ('outlet', 'patch'), ('walls', 'wall'),
               ('frontAndBack', 'empty'))

FILE = os.path.join('system', 'blockMeshDict.alternatingColumns')


def body(width, height, depth, nx, ny):
    """vertices, blocks and boundary of the mesh: nx blocks of 1 x ny x 1
    cells side by side; block i spans x_i .. x_i+1 and, for odd i, is the
    even block turned about the vertical (x -> x_i + x_i+1 - x, z ->
    depth - z: its local origin at the back of x_i+1)."""
    x = [i*width/nx for i in range(nx + 1)]

    def v(i, top, back):
        # four vertices at each x_i: (x_i, top*height, back*depth)
        return 4*i + top + 2*back

    verts = ['    (%.12g %.12g %.12g)' % (x[i], top*height, back*depth)
             for i in range(nx + 1) for back in (0, 1) for top in (0, 1)]
    blocks, faces = [], {name: [] for name, _ in PATCH_TYPES}
    for i in range(nx):
        a, b = (i, i + 1) if i % 2 == 0 else (i + 1, i)
        f, k = (0, 1) if i % 2 == 0 else (1, 0)      # front, back of the turn
        hexv = [v(a, 0, f), v(b, 0, f), v(b, 1, f), v(a, 1, f),
                v(a, 0, k), v(b, 0, k), v(b, 1, k), v(a, 1, k)]
        blocks.append('    hex (%s) (1 %d 1) simpleGrading (1 1 1)'
                      % (' '.join(map(str, hexv)), ny))

        def q(*n):
            return '(%s)' % ' '.join(str(hexv[m]) for m in n)

        faces['inlet'].append(q(0, 4, 5, 1))
        faces['outlet'].append(q(3, 2, 6, 7))
        faces['frontAndBack'] += [q(0, 1, 2, 3), q(4, 7, 6, 5)]
        # the walls: the block's local face (0 3 7 4) lies on x_a, (1 5 6 2)
        # on x_b
        if i == 0:
            faces['walls'].append(q(0, 3, 7, 4) if a == 0 else q(1, 5, 6, 2))
        if i == nx - 1:
            faces['walls'].append(q(0, 3, 7, 4) if a == nx else q(1, 5, 6, 2))
    boundary = ''.join('    %s\n    {\n        type %s;\n        faces\n'
                       '        (\n            %s\n        );\n    }\n'
                       % (n, t, '\n            '.join(faces[n]))
                       for n, t in PATCH_TYPES)
    return ('vertices\n(\n%s\n);\n\nblocks\n(\n%s\n);\n\nboundary\n(\n%s);\n'
            % ('\n'.join(verts), '\n'.join(blocks), boundary))


def write(case):
    """Write the case's system/blockMeshDict.alternatingColumns from its
    caseSettings (width, height, depth, nx, ny); returns its path."""
    nx, ny = int(case_setting(case, 'nx')), int(case_setting(case, 'ny'))
    w, h, d = (case_setting(case, k) for k in ('width', 'height', 'depth'))
    if nx < 2:
        raise ValueError('%s/system/caseSettings: nx %d: alternating columns '
                         'need at least 2' % (case, nx))
    path = os.path.join(case, FILE)
    with open(path, 'w') as out:
        out.write(HEADER % (nx, ny, w, h, d) + body(w, h, d, nx, ny)
                  + '\n// ' + '*'*73 + ' //\n')
    return path


def run(a):
    """bin/alternatingColumnsMesh: write the blocks of the case a.case."""
    try:
        path = write(a.case)
    except ValueError as e:
        raise SystemExit('alternatingColumnsMesh: %s' % e)
    print('alternatingColumnsMesh: wrote %s' % path)
