# SPDX-License-Identifier: MIT
"""The course's loop (F5) for 2D rigid bodies, boxes and convex polygons: forces F6, F7 and point forces with
their moments (F18), Euler F20/F21 (or semi-implicit), then collision_passes sweeps (F16) of body pairs (F29
bounding circles and boxes, F24 SAT, F26 contact, F27 impulse, F28 correction) and of planes (F22 contact, F23
impulse, a push out by the depth).

Every expression keeps the operands and the order of core's code (core/engine/rigid_world.cpp, core/rigid2d,
core/collision/polygon_contact.cpp, core/response/rigid_impulse.cpp) so that the numbers match core's to the
last bit. In 2D, a x b = a.x b.y - a.y b.x and w x r = (-w r.y, w r.x).
"""
import math

from broadphase import find_pairs


def cross(ax, ay, bx, by):
    return ax * by - ay * bx


def rotate(angle, x, y):
    """R(angle) (x, y), the matrix product as core computes it."""
    c, s = math.cos(angle), math.sin(angle)
    return (c * x + -s * y, s * x + c * y)


def normalized(x, y):
    length_squared = x * x + y * y
    if length_squared > 0.0:
        root = math.sqrt(length_squared)
        return (x / root, y / root)
    return (x, y)


class Body:
    def __init__(self, data, mistakes):
        self.name = data["name"]
        if data["shape"] == "box":
            hx, hy = 0.5 * data["size"][0], 0.5 * data["size"][1]
            self.local = [(-hx, -hy), (hx, -hy), (hx, hy), (-hx, hy)]
        else:
            self.local = [tuple(v) for v in data["vertices"]]
        self.x, self.y = data["position"][0], data["position"][1]
        self.vx, self.vy = data["velocity"][0], data["velocity"][1]
        self.angle = data["angle"]
        self.omega = data["angular_velocity"]
        inertia = data["inertia"]  # F19 about G, as core computes it
        if "corner-inertia" in mistakes:  # F19 about vertex 0 (Huygens' m d^2 added: a mistake kept for verify)
            v0 = self.local[0]
            inertia += data["mass"] * (v0[0] * v0[0] + v0[1] * v0[1])
        self.inv_mass = 1.0 / data["mass"]
        self.inv_inertia = 1.0 / inertia
        self.damping = data["damping"]
        self.point_forces = [(tuple(f["force"]), tuple(f["point"]), f["frame"] == "body", f["until"])
                             for f in data["point_forces"]]
        self.bounding_radius = 0.0
        for vx, vy in self.local:
            self.bounding_radius = max(self.bounding_radius, math.sqrt(vx * vx + vy * vy))
        self.refresh()

    def refresh(self):
        """The world outline and its bounding box at the current state."""
        c, s = math.cos(self.angle), math.sin(self.angle)
        x, y = self.x, self.y
        self.world = [(x + (c * lx + -s * ly), y + (s * lx + c * ly)) for lx, ly in self.local]
        xs = [p[0] for p in self.world]
        ys = [p[1] for p in self.world]
        self.lo = (min(xs), min(ys))
        self.hi = (max(xs), max(ys))

    def point_velocity(self, px, py):
        """F17: v_P = v_G + w x GP."""
        rx, ry = px - self.x, py - self.y
        return (self.vx + -self.omega * ry, self.vy + self.omega * rx)


class Plane:
    def __init__(self, data):
        self.name = data["name"]
        self.x, self.y = data["point"][0], data["point"][1]
        self.nx, self.ny = normalized(data["normal"][0], data["normal"][1])  # core normalises its xy part again


class RigidWorld:
    def __init__(self, scene, symplectic, mistakes):
        self.symplectic = symplectic
        self.mistakes = mistakes
        self.dt = scene["dt"]
        self.passes = scene["solver"]["collision_passes"]
        self.steps = 0
        gx, gy = scene["gravity"][0], scene["gravity"][1]
        if "gravity-sign" in mistakes:  # F6 with the sign of g reversed (a mistake kept for verify)
            gx, gy = -gx, -gy
        self.gx, self.gy = gx, gy
        self.bodies = [Body(b, mistakes) for b in scene["bodies"]]
        self.planes = [Plane(p) for p in scene["planes"]]
        index = {b.name: i for i, b in enumerate(self.bodies)}
        n = len(self.bodies)
        self.pair_restitution = {}
        self.plane_restitution = [dict() for _ in range(n)]
        for c in scene["contacts"]:
            i = index[c["body"]]
            if c["other_kind"] == "body":
                self.pair_restitution[i * n + index[c["other"]]] = c["restitution"]
            else:
                self.plane_restitution[i][c["other"]] = c["restitution"]
        self.default_restitution = scene["default_material"]["restitution"]
        self.impulse_e = (lambda e: e - 1.0) if "e-for-one-plus-e" in mistakes else (lambda e: e)

    # One step, in the order of RigidWorld::step.
    def step(self):
        forces = [self.forces(b) for b in self.bodies]
        for b, (fx, fy, torque) in zip(self.bodies, forces):
            self.integrate(b, fx, fy, torque)
            b.refresh()
        self.steps += 1
        for _ in range(self.passes):  # F16
            if len(self.bodies) > 1:
                self.resolve_pairs()
            self.resolve_planes()

    def forces(self, b):
        """F6 weight and F7 damping at G, and the point forces whose `until` is after t with their moments (F18)."""
        fx = self.gx / b.inv_mass - b.damping * b.vx
        fy = self.gy / b.inv_mass - b.damping * b.vy
        torque = 0.0
        t = self.steps * self.dt  # the start of this step
        for (force_x, force_y), (point_x, point_y), body_frame, until in b.point_forces:
            if not t < until:
                continue
            if body_frame:
                force_x, force_y = rotate(b.angle, force_x, force_y)
            dx, dy = rotate(b.angle, point_x, point_y)
            at_x, at_y = b.x + dx, b.y + dy
            fx += force_x
            fy += force_y
            torque += cross(at_x - b.x, at_y - b.y, force_x, force_y)  # F18: r x F about G
        return fx, fy, torque

    def integrate(self, b, fx, fy, torque):
        """F20, F21 with F4 (x, angle move with the old v, w) or semi-implicit Euler (with the new ones)."""
        dt = self.dt
        if "force-not-over-mass" in self.mistakes:  # v += F dt (a mistake kept for verify)
            fx, fy = fx / b.inv_mass, fy / b.inv_mass
        if "no-inverse-inertia" in self.mistakes:  # w += M dt (a mistake kept for verify)
            torque = torque / b.inv_inertia
        if not self.symplectic:
            b.x += b.vx * dt
            b.y += b.vy * dt
            b.angle += b.omega * dt
        h = b.inv_mass * dt
        b.vx += fx * h
        b.vy += fy * h
        b.omega += torque * b.inv_inertia * dt  # F20: M = I_G dw/dt
        if self.symplectic:
            b.x += b.vx * dt
            b.y += b.vy * dt
            b.angle += b.omega * dt

    def resolve_pairs(self):
        """F29 on bounding circles (positions at the start of the sweep), bounding boxes, then F24/F26, F27, F28."""
        bodies = self.bodies
        n = len(bodies)
        xs = [b.x for b in bodies]
        ys = [b.y for b in bodies]
        pairs = find_pairs(xs, ys, [0.0] * n, [b.bounding_radius for b in bodies])
        for i, j in pairs:
            b1, b2 = bodies[i], bodies[j]
            if (b1.lo[0] > b2.hi[0] or b1.lo[1] > b2.hi[1]) or (b2.lo[0] > b1.hi[0] or b2.lo[1] > b1.hi[1]):
                continue
            contact = polygon_contact(b1.world, b2.world)
            if contact is None:
                continue
            depth, (nx, ny), (px, py) = contact  # the normal points from body 2 (j) to body 1 (i)
            spin1, spin2 = b1.omega, b2.omega
            v1, v2 = b1.point_velocity(px, py), b2.point_velocity(px, py)
            vn = (v1[0] - v2[0]) * nx + (v1[1] - v2[1]) * ny
            e = self.impulse_e(self.pair_restitution.get(i * n + j, self.default_restitution))
            pair_impulse(b1, b2, px, py, *self.impulse_normal(nx, ny, vn), e)  # F27
            self.mistaken_spin(b1, spin1)
            self.mistaken_spin(b2, spin2)
            if "no-correction" not in self.mistakes:  # F28 (corrected): the lighter body moves more
                w1 = b1.inv_mass / (b1.inv_mass + b2.inv_mass)
                a, c = w1 * depth, (1.0 - w1) * depth
                b1.x += a * nx
                b1.y += a * ny
                b2.x -= c * nx
                b2.y -= c * ny
            b1.refresh()
            b2.refresh()

    def resolve_planes(self):
        """F22 (the mean of the vertices behind), F23 while approaching, then G += D n."""
        for i, b in enumerate(self.bodies):
            for plane in self.planes:
                contact = plane_contact(b.world, plane)
                if contact is None:
                    continue
                depth, (px, py) = contact
                nx, ny = plane.nx, plane.ny
                spin = b.omega
                v = b.point_velocity(px, py)
                vn = v[0] * nx + v[1] * ny
                e = self.impulse_e(self.plane_restitution[i][plane.name])
                plane_impulse(b, px, py, *self.impulse_normal(nx, ny, vn), e)  # F23
                self.mistaken_spin(b, spin)
                if "no-correction" not in self.mistakes:
                    b.x += depth * nx
                    b.y += depth * ny
                b.refresh()

    def impulse_normal(self, nx, ny, vn):
        """n; under the separating-impulse mistake -n for a separating contact, which gets F23/F27's impulse."""
        if "separating-impulse" in self.mistakes and vn >= 0.0:
            return (-nx, -ny)
        return (nx, ny)

    def mistaken_spin(self, b, before):
        """The angular mistakes of F23/F27, applied to the change the impulse made to w."""
        change = b.omega - before
        if "angular-sign" in self.mistakes:
            b.omega = before - change
        if "no-inverse-inertia" in self.mistakes:
            b.omega = before + change / b.inv_inertia

    def rows(self):
        """(name, x, y, angle, vx, vy, omega) of each body in scene order."""
        return ((b.name, b.x, b.y, b.angle, b.vx, b.vy, b.omega) for b in self.bodies)


def plane_impulse(b, px, py, nx, ny, e):
    """F23: j = -(1 + e) v_P.n / (1/m + (GP x n)^2 / I); v_G += j/m n; w += (GP x j n)/I; only while approaching."""
    v = b.point_velocity(px, py)
    vn = v[0] * nx + v[1] * ny
    if vn >= 0.0:
        return
    rn = cross(px - b.x, py - b.y, nx, ny)
    j = -(1.0 + e) * vn / (b.inv_mass + rn * rn * b.inv_inertia)
    a = j * b.inv_mass
    b.vx += a * nx
    b.vy += a * ny
    b.omega += j * rn * b.inv_inertia


def pair_impulse(b1, b2, px, py, nx, ny, e):
    """F27 at P, n from body 2 to body 1: equal and opposite impulses j n and -j n; only while approaching."""
    v1, v2 = b1.point_velocity(px, py), b2.point_velocity(px, py)
    vn = (v1[0] - v2[0]) * nx + (v1[1] - v2[1]) * ny
    if vn >= 0.0:
        return
    r1n = cross(px - b1.x, py - b1.y, nx, ny)
    r2n = cross(px - b2.x, py - b2.y, nx, ny)
    k = b1.inv_mass + b2.inv_mass + r1n * r1n * b1.inv_inertia + r2n * r2n * b2.inv_inertia
    j = -(1.0 + e) * vn / k
    a1, a2 = j * b1.inv_mass, j * b2.inv_mass
    b1.vx += a1 * nx
    b1.vy += a1 * ny
    b2.vx -= a2 * nx
    b2.vy -= a2 * ny
    b1.omega += j * r1n * b1.inv_inertia
    b2.omega -= j * r2n * b2.inv_inertia


def plane_contact(world, plane):
    """F22: (depth of the deepest vertex, the mean of the vertices behind the plane), or None."""
    sum_x = sum_y = 0.0
    count = 0
    depth = 0.0
    for px, py in world:
        s = (px - plane.x) * plane.nx + (py - plane.y) * plane.ny
        if s >= 0.0:
            continue
        sum_x += px
        sum_y += py
        count += 1
        if -s > depth:
            depth = -s
    if count == 0:
        return None
    return depth, (sum_x / count, sum_y / count)


def project(vertices, ux, uy):
    """The interval of the projections p.u of the vertices."""
    lo = hi = vertices[0][0] * ux + vertices[0][1] * uy
    for px, py in vertices:
        d = px * ux + py * uy
        if d < lo:
            lo = d
        if hi < d:
            hi = d
    return lo, hi


def smallest_overlap(a, b):
    """F24 over the edge normals of a, then of b: (overlap, axis) of the smallest overlap, the axis from b to a."""
    best_depth, best_axis = math.inf, (0.0, 0.0)
    for edges in (a, b):
        count = len(edges)
        for i in range(count):
            ex, ey = edges[(i + 1) % count][0] - edges[i][0], edges[(i + 1) % count][1] - edges[i][1]
            ux, uy = normalized(ey, -ex)  # the outside of a counter-clockwise edge is on its right
            lo_a, hi_a = project(a, ux, uy)
            lo_b, hi_b = project(b, ux, uy)
            plus, minus = hi_b - lo_a, hi_a - lo_b
            if plus < best_depth:
                best_depth, best_axis = plus, (ux, uy)
            if minus < best_depth:
                best_depth, best_axis = minus, (-ux, -uy)
    return best_depth, best_axis


def contains_point(vertices, px, py, tol):
    """p inside the convex counter-clockwise outline or on its boundary, within tol of each edge line."""
    count = len(vertices)
    for i in range(count):
        sx, sy = vertices[i]
        ex, ey = vertices[(i + 1) % count][0] - sx, vertices[(i + 1) % count][1] - sy
        if cross(ex, ey, px - sx, py - sy) < -tol * math.sqrt(ex * ex + ey * ey):
            return False
    return True


def polygon_contact(a, b):
    """F24 + F26: (depth, normal from b to a, contact point), or None when separated or touching."""
    depth, normal = smallest_overlap(a, b)
    if not depth > 0.0:
        return None
    # F26: the mean of the vertices of each polygon inside the other (a vertex on the boundary counts).
    xs = [p[0] for p in a] + [p[0] for p in b]
    ys = [p[1] for p in a] + [p[1] for p in b]
    tol = 1e-12 * max(max(xs) - min(xs), max(ys) - min(ys))
    sum_x = sum_y = 0.0
    count = 0
    for outline, other in ((a, b), (b, a)):
        for px, py in outline:
            if contains_point(other, px, py, tol):
                sum_x += px
                sum_y += py
                count += 1
    if count == 0:  # two bars crossing: no vertex inside either, the points where the edges cross
        sum_x, sum_y, count = edge_crossings(a, b)
    if count > 0:
        return depth, normal, (sum_x / count, sum_y / count)
    return depth, normal, (0.5 * (a[0][0] + b[0][0]), 0.5 * (a[0][1] + b[0][1]))


def edge_crossings(a, b):
    """The sum and count of the points where an edge of a crosses an edge of b (parallel edges skipped)."""
    sum_x = sum_y = 0.0
    count = 0
    for i in range(len(a)):
        px, py = a[i]
        rx, ry = a[(i + 1) % len(a)][0] - px, a[(i + 1) % len(a)][1] - py
        for k in range(len(b)):
            qx, qy = b[k]
            sx, sy = b[(k + 1) % len(b)][0] - qx, b[(k + 1) % len(b)][1] - qy
            denom = cross(rx, ry, sx, sy)
            if denom == 0.0:
                continue
            qpx, qpy = qx - px, qy - py
            t = cross(qpx, qpy, sx, sy) / denom
            w = cross(qpx, qpy, rx, ry) / denom
            if t < 0.0 or t > 1.0 or w < 0.0 or w > 1.0:
                continue
            sum_x += px + t * rx
            sum_y += py + t * ry
            count += 1
    return sum_x, sum_y, count
