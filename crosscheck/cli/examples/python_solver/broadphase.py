# SPDX-License-Identifier: MIT
"""F29, the broad phase: which pairs of spheres (or bounding circles) may touch, found by sort and sweep on x.

core's broad phases all return exactly the pairs (i < j) with d.d <= (r_i + r_j)^2, sorted by (i, j), computed on
the positions at the start of a sweep over the pairs (core/broadphase/pair_set.h, withinReach). This one returns
the same list: the sweep only culls (with a generous margin, so that it never decides a boundary case), and the
exact test is core's, with the same operands in the same order.
"""

# Relative widening of the culling reach: far above the rounding of x_j - x_i, far below any real gap.
CULL_WIDEN = 1e-6
INFINITY = float("inf")


def within_reach(dx, dy, dz, ri, rj):
    """F29's exact test as core writes it: (dx dx + dy dy) + dz dz <= s s with s = r_i + r_j (margin 0)."""
    s = (ri + rj) + 0.0
    return (dx * dx + dy * dy) + dz * dz <= s * s


def find_pairs(xs, ys, zs, rs):
    """The pairs (i, j), i < j, of bodies within reach, sorted by i then j.

    xs, ys, zs, rs: lists of the centres' coordinates and the radii (m)."""
    n = len(xs)
    if n < 2:
        return []
    if not all(-INFINITY < x < INFINITY for x in xs):  # a diverged run: no order to sweep in
        return [(i, j) for i in range(n) for j in range(i + 1, n)
                if within_reach(xs[i] - xs[j], ys[i] - ys[j], zs[i] - zs[j], rs[i], rs[j])]
    order = sorted(range(n), key=xs.__getitem__)
    largest_radius = max(rs)
    found = []
    for p in range(n - 1):
        i = order[p]
        xi, yi, zi, ri = xs[i], ys[i], zs[i], rs[i]
        # A partner within reach has |x_j - x_i| <= r_i + r_j <= r_i + r_max.
        reach = (ri + largest_radius) * (1.0 + CULL_WIDEN)
        for q in range(p + 1, n):
            j = order[q]
            if xs[j] - xi > reach:
                break
            if abs(ys[j] - yi) > reach or abs(zs[j] - zi) > reach:  # |dy|, |dz| <= |d| too: cheap culls
                continue
            # Always i - j with i < j, as core's brute force does (the squares make the sign irrelevant anyway).
            if i < j:
                a, b = i, j
            else:
                a, b = j, i
            if within_reach(xs[a] - xs[b], ys[a] - ys[b], zs[a] - zs[b], rs[a], rs[b]):
                found.append(a * n + b)
    found.sort()
    return [divmod(key, n) for key in found]
