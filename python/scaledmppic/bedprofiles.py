# -----------------------------------------------------------------------------
# scaledmppic.bedprofiles: what bin/bedProfiles does (its header lists the
# options and what it writes).
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
import csv
import os
import sys
from .foamio import (read_internal, grid_indices, case_setting,
                    time_dirs)
from .runmeasures import solids_flux_field

def run(a):
    """bin/bedProfiles: what the command does with its options a."""
    case = a.case
    C = read_internal(os.path.join(case, '0', 'C'))
    n = len(C)
    tt = [t for t in time_dirs(case) if float(t) > 0]
    if not tt:
        sys.exit('bedProfiles: no time directory with results in %s' % case)
    last = tt[-1]
    mean = os.path.join(case, last, 'alpha.airMean')
    if not os.path.exists(mean):
        sys.exit('bedProfiles: no time averages at %s (did the run pass '
                 'statsStart?)' % last)
    eps = [1 - x for x in read_internal(mean, n)]
    alphas = read_internal(os.path.join(case, last, 'kinematicCloud:alphasMean'), n)
    alphasU = read_internal(os.path.join(case, last, solids_flux_field(case, last)
                                         + 'Mean'), n)
    vp = [u[1]/s if s > 1e-6 else 0.0 for u, s in zip(alphasU, alphas)]

    nx, ny = int(case_setting(case, 'nx')), int(case_setting(case, 'ny'))
    width, height = case_setting(case, 'width'), case_setting(case, 'height')
    ix, iy = grid_indices(C, 0, 0, width, height, nx, ny)
    ys = [(j + 0.5)*height/ny for j in range(ny)]
    xs = [(i + 0.5)*width/nx for i in range(nx)]
    h = case_setting(case, 'profileHeight')
    jrow = min(range(ny), key=lambda j: abs(ys[j] - h))
    yrow = ys[jrow]
    lateral = sorted((xs[i], e, v) for i, j, e, v in zip(ix, iy, eps, vp)
                     if j == jrow)
    sums = [0.0]*ny
    for j, e in zip(iy, eps):
        sums[j] += e
    axial = [(ys[j], sums[j]/nx) for j in range(ny)]

    out = os.path.join(case, 'profiles')
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, 'axial.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(['z_m', 'eps_s'])
        w.writerows(axial)
    with open(os.path.join(out, 'lateral.csv'), 'w', newline='') as f:
        w = csv.writer(f)
        w.writerow(['x_m', 'eps_s', 'v_p_m_per_s'])
        w.writerows(lateral)
    print('bedProfiles: time averages at t = %s; lateral profiles at h = %.4g m;'
          ' wrote %s/axial.csv, lateral.csv' % (last, yrow, out))

    try:
        import numpy as np
        import matplotlib
        matplotlib.use('Agg')
        import matplotlib.pyplot as plt
    except ImportError:
        print('bedProfiles: no numpy/matplotlib for %s (Debian: '
              'python3-numpy python3-matplotlib); no pictures' % sys.executable)
        return

    fig, ax = plt.subplots(1, 3, figsize=(12, 4))
    ax[0].plot([e for _, e in axial], [z for z, _ in axial])
    ax[0].set_xlabel('time-averaged $\\varepsilon_s$')
    ax[0].set_ylabel('height (m)')
    ax[0].set_title('axial profile')
    ax[1].plot([x for x, _, _ in lateral], [e for _, e, _ in lateral], 'o-')
    ax[1].set_xlabel('x (m)')
    ax[1].set_ylabel('time-averaged $\\varepsilon_s$')
    ax[1].set_title('h = %.3g m' % yrow)
    ax[2].plot([x for x, _, _ in lateral], [v for _, _, v in lateral], 'o-')
    ax[2].axhline(0, color='k', lw=0.5)
    ax[2].set_xlabel('x (m)')
    ax[2].set_ylabel('time-averaged $v_p$ (m/s)')
    ax[2].set_title('h = %.3g m' % yrow)
    for x in ax:
        x.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(os.path.join(out, 'profiles.png'), dpi=110)

    # snapshots of eps_s on the structured grid
    k = max(1, len(tt)//a.snapshots)
    shots = tt[::k][-a.snapshots:]
    fig, ax = plt.subplots(1, len(shots), figsize=(1.6*len(shots) + 1, 6),
                           squeeze=False)
    for axi, t in zip(ax[0], shots):
        g = np.zeros((len(ys), len(xs)))
        for i, j, v in zip(ix, iy, read_internal(os.path.join(case, t, 'alpha.air'), n)):
            g[j, i] = 1 - v
        im = axi.imshow(g, origin='lower', cmap='jet', vmin=0, vmax=0.6,
                        extent=(0, width, 0, height), aspect='auto')
        axi.set_title('t = %s s' % t, fontsize=9)
        axi.set_xticks([])
    ax[0][0].set_ylabel('height (m)')
    for axi in ax[0][1:]:
        axi.set_yticklabels([])
    fig.colorbar(im, ax=ax[0].tolist(), label='$\\varepsilon_s$')
    fig.savefig(os.path.join(out, 'snapshots.png'), dpi=110)
    print('bedProfiles: wrote %s/profiles.png, snapshots.png' % out)
