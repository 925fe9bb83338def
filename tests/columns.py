# -----------------------------------------------------------------------------
# The static balance of a settled column, for the packing tests: from the
# surface down, d(stress)/dz = (rho_p - rho_g) g eps_s, with eps_s the
# inverse of a stress function of the solids fraction.
# License: GPL-3.0-or-later (see LICENSE)
# -----------------------------------------------------------------------------
RHO_P, RHO_G, G = 2500.0, 1.2, 9.81


def static_column(solid_height, stress, eps_max, dz=1e-5):
    """A column at rest holding solid_height of solids (volume per area):
    [(depth below its surface, eps_s)], the bottom last. stress(eps) must
    grow with eps on (0, eps_max)."""
    def eps_of(s):        # invert stress(eps) = s by bisection
        lo, hi = 0.0, eps_max
        for _ in range(80):
            mid = 0.5*(lo + hi)
            if stress(mid) < s:
                lo = mid
            else:
                hi = mid
        return 0.5*(lo + hi)
    placed, weight, z, prof = 0.0, 0.0, 0.0, []
    eps = eps_of(1e-6)    # a thin layer at the surface
    while placed < solid_height:
        weight += (RHO_P - RHO_G)*G*eps*dz
        eps = eps_of(weight)
        placed += eps*dz
        z += dz
        prof.append((z, eps))
    return prof
